"""Optimization problems: a picklable spec that each worker process turns into an evaluator once.

Diagrams do not pickle, so a worker receives a ``ProblemSpec`` (a problem kind and
YAML texts) plus parameter vectors, builds its evaluator the first time it sees a
spec, and reuses it for every later vector (the per-process memo below).
"""

import dataclasses
import hashlib
import importlib
import pickle
from collections.abc import Callable
from typing import Any

import numpy as np


@dataclasses.dataclass(frozen=True)
class ProblemSpec:
    kind: str
    """Key into PROBLEM_KINDS."""
    payload: tuple[tuple[str, str], ...] = ()
    """Named texts (YAML) and settings the kind needs, as (key, value) pairs."""
    module: str = ""
    """Module whose import registers ``kind`` (a worker process imports it on first use); empty =
    a kind defined here."""

    def key(self) -> str:
        return hashlib.sha256(pickle.dumps(self)).hexdigest()

    def get(self, name: str, default: str | None = None) -> str | None:
        return dict(self.payload).get(name, default)


Evaluator = Callable[[np.ndarray], tuple[float, dict[str, Any]]]
PROBLEM_KINDS: dict[str, Callable[[ProblemSpec], Evaluator]] = {}
_EVALUATORS: dict[str, Evaluator] = {}


def problem_kind(name: str) -> Callable[[Callable[[ProblemSpec], Evaluator]], Callable[[ProblemSpec], Evaluator]]:
    def wrap(factory: Callable[[ProblemSpec], Evaluator]) -> Callable[[ProblemSpec], Evaluator]:
        PROBLEM_KINDS[name] = factory
        return factory

    return wrap


def evaluate(spec: ProblemSpec, x: np.ndarray) -> tuple[float, dict[str, Any]]:
    """Worker entry point: fitness (lower is better) and details for one parameter vector."""
    key = spec.key()
    evaluator = _EVALUATORS.get(key)
    if evaluator is None:
        if spec.kind not in PROBLEM_KINDS and spec.module:
            importlib.import_module(spec.module)
        if spec.kind not in PROBLEM_KINDS:
            raise KeyError(f"optimization problem kind {spec.kind!r} is not registered; known: {', '.join(sorted(PROBLEM_KINDS))}")
        evaluator = PROBLEM_KINDS[spec.kind](spec)
        _EVALUATORS[key] = evaluator
    return evaluator(np.asarray(x, dtype=float))


@problem_kind("rosenbrock")
def _rosenbrock(spec: ProblemSpec) -> Evaluator:
    """Analytic test problem (no simulation)."""

    def f(x: np.ndarray) -> tuple[float, dict]:
        return float(np.sum(100.0 * (x[1:] - x[:-1] ** 2) ** 2 + (1.0 - x[:-1]) ** 2)), {}

    return f


@problem_kind("sphere")
def _sphere(spec: ProblemSpec) -> Evaluator:
    """Analytic test problem: squared distance to the all-ones vector (``sleep`` seconds per call)."""
    import time

    pause = float(spec.get("sleep", "0"))

    def f(x: np.ndarray) -> tuple[float, dict]:
        if pause:
            time.sleep(pause)
        return float(np.sum((x - 1.0) ** 2)), {}

    return f


@problem_kind("standing_energy")
def _standing_energy(spec: ProblemSpec) -> Evaluator:
    """Tiny simulation problem for executor tests: scale the standing gains, score energy plus sway."""
    from hydrowalk.environment import Environment
    from hydrowalk.runner import run_scenario
    from hydrowalk.scenario import load_scenario

    duration = float(spec.get("duration", "0.2"))
    base = load_scenario("standing", [f"duration: {duration}", "start: {joint_noise: 0.01}"])
    gains = dict(base.blocks["controller"].gains)

    def f(x: np.ndarray) -> tuple[float, dict]:
        scale = float(np.clip(1.0 + x[0], 0.2, 3.0))
        base.blocks["controller"].gains = {k: [v[0] * scale, v[1]] for k, v in gains.items()}
        m = run_scenario(base, Environment(name="dry"), progress=False).metrics
        return float(m["energy"] + 10.0 * abs(m["mean_sagittal_speed"] or 0.0)), {"status": m["status"]}

    return f
