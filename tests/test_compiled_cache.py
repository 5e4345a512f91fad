"""Compiled and cached kernels give the same bits: a process that compiles the kernels (empty
numba cache) and one that loads them from that cache evaluate fixed inputs identically."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from hydrowalk.liquid._jit import HAVE_NUMBA

ROOT = Path(__file__).resolve().parents[1]

# Fixed inputs through the liquid kernel (bodies wholly wet, crossing a flat surface, under a
# sloped one) and through the controller's rotation kernels; prints the results' bytes and
# whether ``evaluate`` was compiled or loaded from the cache.
SCRIPT = r"""
import numpy as np
from hydrowalk.control.rotations import matrix_to_rpy, rotation_log, rpy_to_matrix
from hydrowalk.liquid.immersion import SHAPE_ROW, quadrature_rule
from hydrowalk.liquid.kernel import BODY_SIZE, OUT_SIZE, STEP_SIZE, evaluate

rng = np.random.default_rng(7)
nb, ne = 4, 1500
poses = np.zeros((nb, 3, 4))
for b in range(nb):
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    poses[b, :, :3] = q * np.sign(np.linalg.det(q))
poses[:, :, 3] = [[0.0, 0.0, 0.5], [0.3, 0.1, 0.5], [0.6, 0.0, 1.0], [0.9, -0.1, 0.95]]
velocities = rng.normal(size=(nb, 6))
bodies = np.zeros((nb, BODY_SIZE))
bodies[:, 3] = 0.3
bodies[:, 4:7] = rng.normal(scale=0.1, size=(nb, 3))
elements = rng.normal(scale=0.1, size=(6, nb * ne))
element_start = np.arange(nb + 1, dtype=np.int64) * ne
shapes = np.zeros((0, SHAPE_ROW))
shape_start = np.zeros(nb + 1, dtype=np.int64)
nodes, weights = quadrature_rule(8)
step = np.zeros(STEP_SIZE)
step[1:4] = 1000.0, 1.0, 1.0
step[4:7] = 0.2, 0.0, 0.0
step[9], step[11] = -9.81, 1.0
results = []
for profile in (np.array([[0.0, 1.0]]), np.array([[0.0, 0.9], [1.0, 1.1]])):
    out = np.zeros((nb, OUT_SIZE))
    evaluate(poses, velocities, step, profile, bodies, elements, element_start, shapes, shape_start, nodes, weights, out)
    results.append(out)
R = rpy_to_matrix(rng.uniform(-1.5, 1.5, size=(50, 3)))
results += [R, matrix_to_rpy(R), rotation_log(R)]
print(sum(evaluate.stats.cache_hits.values()), sum(evaluate.stats.cache_misses.values()))
print(" ".join(r.tobytes().hex() for r in results))
"""


def run(cache: Path) -> tuple[str, list[str]]:
    """(hits and misses of ``evaluate`` on the cache, each result's bytes) of one fresh process."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache), "PYTHONPATH": str(ROOT)}
    words = subprocess.run([sys.executable, "-c", SCRIPT], env=env, cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    return " ".join(words[:2]), words[2:]


@pytest.mark.skipif(not HAVE_NUMBA, reason="numba not installed")
def test_first_run_after_compiling_matches_runs_from_the_cache(tmp_path):
    counts_cold, cold = run(tmp_path)
    counts_warm, warm = run(tmp_path)
    assert counts_cold == "0 1", "the first process should compile evaluate"
    assert counts_warm == "1 0", "the second process should load evaluate from the cache"
    names = ["liquid, flat surface", "liquid, sloped surface", "rpy_to_matrix", "matrix_to_rpy", "rotation_log"]
    assert [name for name, a, b in zip(names, cold, warm, strict=True) if a != b] == []
