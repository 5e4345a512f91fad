"""Compiled and cached kernels give the same bits: a process that compiles the kernels (empty
numba cache) and one that loads them from that cache evaluate fixed inputs identically."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from hydrowalk.liquid._jit import HAVE_NUMBA

ROOT = Path(__file__).resolve().parents[1]

# The liquid kernel on fixed inputs: bodies wholly wet, crossing a flat surface, under a sloped one.
LIQUID = r"""
import numpy as np
from hydrowalk.liquid.immersion import SHAPE_ROW, quadrature_rule
from hydrowalk.liquid.kernel import BODY_SIZE, OUT_SIZE, STEP_SIZE, evaluate as kernel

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
    kernel(poses, velocities, step, profile, bodies, elements, element_start, shapes, shape_start, nodes, weights, out)
    results.append(out)
"""

# The controller's swing-leg inverse kinematics (a kernel calling kernels of other modules) on
# random poses and targets.
CONTROLLER = r"""
import numpy as np
from hydrowalk.control.swing_ik import swing_ik_kernel as kernel

rng = np.random.default_rng(7)
results = [np.zeros((50, 9))]
for out in results[0]:
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    R_p = np.ascontiguousarray(q * np.sign(np.linalg.det(q)))
    leg = (np.array([0.0, 0.0, -0.4]), np.array([0.02, 0.0, -0.4]), np.eye(3), np.full(3, -1.5), np.full(3, 1.5), 0.0, 2.5, 0.3, 0.98)
    p_p, v_p, w_p = rng.normal(size=3), rng.normal(size=3), rng.normal(size=3)
    target = np.concatenate([p_p + R_p @ np.array([0.1, 0.1, -0.6]) + rng.normal(scale=0.1, size=3), rng.normal(size=3)])
    kernel(R_p, p_p, v_p, w_p, np.array([0.0, 0.1, -0.1]), target, leg, 5e-4, 50.0, out)
"""

# Appended to either: how often the entry kernel was loaded from the cache and compiled, then
# each result's bytes.
REPORT = r"""
print(sum(kernel.stats.cache_hits.values()), sum(kernel.stats.cache_misses.values()))
print(" ".join(r.tobytes().hex() for r in results))
"""


def run(script: str, cache: Path) -> tuple[str, list[str]]:
    """(cache hits and misses of the entry kernel, each result's bytes) of one fresh process."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache), "PYTHONPATH": str(ROOT)}
    words = subprocess.run(
        [sys.executable, "-c", script + REPORT], env=env, cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.split()
    return " ".join(words[:2]), words[2:]


def differing(script: str, names: list[str], cache: Path) -> list[str]:
    """Names of the results that differ between a process compiling into ``cache`` (empty) and
    one loading from it."""
    counts_cold, cold = run(script, cache)
    counts_warm, warm = run(script, cache)
    assert counts_cold == "0 1", "the first process should compile the kernel"
    assert counts_warm == "1 0", "the second process should load it from the cache"
    return [name for name, a, b in zip(names, cold, warm, strict=True) if a != b]


@pytest.mark.skipif(not HAVE_NUMBA, reason="numba not installed")
def test_the_liquid_after_compiling_matches_the_liquid_from_the_cache(tmp_path):
    assert differing(LIQUID, ["flat surface", "sloped surface"], tmp_path) == []


@pytest.mark.long
@pytest.mark.skipif(not HAVE_NUMBA, reason="numba not installed")
def test_the_controller_after_compiling_matches_the_controller_from_the_cache(tmp_path):
    assert differing(CONTROLLER, ["swing-leg inverse kinematics"], tmp_path) == []
