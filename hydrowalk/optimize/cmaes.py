"""CMA-ES with IPOP restarts, checkpointed after every generation and resumable bit for bit.

After each generation the run writes, atomically, ``checkpoint.pkl`` (the CMA-ES state
via ``pickle_dumps``, numpy's global RNG state that CMA-ES samples from, the restart
counter and the history), ``log.csv`` / ``log.json`` (best, median, sigma,
evaluations, wall time per generation) and ``convergence.png``, and calls
``on_best`` with the best vector so far. A run killed at any moment and resumed
from its checkpoint redoes the interrupted generation with the same samples, so it
ends exactly where an uninterrupted run would.
"""

import csv
import dataclasses
import json
import os
import pickle
import time
from collections.abc import Callable
from concurrent.futures import Executor
from pathlib import Path

import cma
import numpy as np

from hydrowalk.optimize.problems import ProblemSpec, evaluate
from hydrowalk.optimize.settings import CmaSettings

CHECKPOINT = "checkpoint.pkl"


@dataclasses.dataclass
class OptimizationResult:
    best_x: np.ndarray
    best_f: float
    best_info: dict
    generations: int
    evaluations: int
    wall_time: float
    history: list[dict]
    start_f: float | None = None
    """Fitness of the start vector (``score_start``), None when it was not scored."""


def _new_strategy(x0: np.ndarray, settings: CmaSettings, restart: int, popsize: int, bounds: tuple[np.ndarray, np.ndarray] | None) -> cma.CMAEvolutionStrategy:
    opts = {"seed": settings.seed + 1000 * restart, "verbose": -9, "tolfun": settings.tolfun, "maxiter": settings.max_generations}
    if popsize:
        opts["popsize"] = popsize
    if bounds is not None:
        opts["bounds"] = [list(bounds[0]), list(bounds[1])]
    return cma.CMAEvolutionStrategy(list(x0), settings.sigma0, opts)


def _write_atomic(path: Path, data: bytes) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)


def optimize(
    spec: ProblemSpec,
    x0: np.ndarray,
    settings: CmaSettings,
    out_dir: Path,
    executor: Executor,
    resume: bool = False,
    bounds: tuple[np.ndarray, np.ndarray] | None = None,
    on_best: Callable[[np.ndarray, float, dict], None] | None = None,
    progress: bool = True,
) -> OptimizationResult:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    ckpt_path = out_dir / CHECKPOINT
    if resume and ckpt_path.exists():
        state = pickle.loads(ckpt_path.read_bytes())
        es = pickle.loads(state["es"])
        np.random.set_state(state["rng"])
    else:
        state = {"restart": 0, "popsize": settings.popsize, "history": [], "best_x": np.asarray(x0, float), "best_f": np.inf, "best_info": {}, "evaluations": 0, "elapsed": 0.0, "generation": 0}
        es = _new_strategy(np.asarray(x0, float), settings, 0, settings.popsize, bounds)
        if settings.score_start:
            t0 = time.perf_counter()
            [(start_f, start_info)] = list(executor.map(evaluate, [spec], [np.asarray(x0, float)]))
            state.update(best_f=float(start_f), best_info=start_info, start_f=float(start_f), evaluations=1)
            state["elapsed"] = time.perf_counter() - t0
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=settings.max_generations * (settings.restarts + 1), initial=state["generation"], unit="gen", desc="cma-es")
    t_start = time.perf_counter() - state["elapsed"]
    while True:
        if settings.stop_after and state["generation"] >= settings.stop_after:
            break
        if es.stop():
            if state["restart"] >= settings.restarts:
                break
            state["restart"] += 1
            state["popsize"] = 2 * (state["popsize"] or es.popsize)
            es = _new_strategy(state["best_x"], settings, state["restart"], state["popsize"], bounds)
        candidates = es.ask()
        results = list(executor.map(evaluate, [spec] * len(candidates), candidates))
        fitness = [r[0] for r in results]
        es.tell(candidates, fitness)
        state["evaluations"] += len(candidates)
        state["generation"] += 1
        k = int(np.argmin(fitness))
        if fitness[k] < state["best_f"]:
            state["best_f"], state["best_x"], state["best_info"] = float(fitness[k]), np.asarray(candidates[k], float), results[k][1]
        state["elapsed"] = time.perf_counter() - t_start
        state["history"].append(
            {
                "generation": state["generation"],
                "restart": state["restart"],
                "popsize": len(candidates),
                "best": float(fitness[k]),
                "median": float(np.median(fitness)),
                "best_so_far": state["best_f"],
                "sigma": float(es.sigma),
                "evaluations": state["evaluations"],
                "wall_time": state["elapsed"],
            }
        )
        state["es"] = es.pickle_dumps()
        state["rng"] = np.random.get_state()
        _write_atomic(ckpt_path, pickle.dumps(state))
        _write_logs(out_dir, state["history"])
        if on_best is not None:
            on_best(state["best_x"], state["best_f"], state["best_info"])
        if bar is not None:
            bar.update(1)
            bar.set_postfix_str(f"best {state['best_f']:.4g} sigma {es.sigma:.3g}")
    if bar is not None:
        bar.close()
    plot_convergence(state["history"], out_dir / "convergence.png", state.get("start_f"))
    return OptimizationResult(
        state["best_x"], state["best_f"], state["best_info"], state["generation"], state["evaluations"], state["elapsed"], state["history"],
        state.get("start_f"),
    )  # fmt: skip


def _write_logs(out_dir: Path, history: list[dict]) -> None:
    (out_dir / "log.json").write_text(json.dumps(history, indent=1) + "\n")
    with (out_dir / "log.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(history[0]))
        writer.writeheader()
        writer.writerows(history)


PENALTY_BANDS = ((1e16, 2e16, "falls", "#f4cccc"), (1e15, 1e16, "recovery steps", "#fce5cd"), (1e10, 1.2e11, "speed off", "#fff2cc"))
"""Fitness ranges of the graded penalty tiers (``objective.penalty``), shaded in the convergence plot."""


def plot_convergence(history: list[dict], path: Path, start_f: float | None = None) -> None:
    """Best / median / best-so-far fitness per generation over the penalty tiers, and sigma (and the
    start's fitness as a dashed line when it was scored)."""
    if not history:
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    g = [h["generation"] for h in history]
    fig, (ax, ax_s) = plt.subplots(2, 1, figsize=(7.5, 5.0), sharex=True, height_ratios=(3, 1), constrained_layout=True)
    for lo, hi, label, color in PENALTY_BANDS:
        ax.axhspan(lo, hi, color=color, zorder=0)
        ax.text(g[0], lo * 1.5, label, fontsize=8, color="0.35", va="bottom")
    ax.plot(g, [h["median"] for h in history], lw=1.2, color="tab:orange", marker=".", label="generation median")
    ax.plot(g, [h["best"] for h in history], lw=1.2, color="tab:blue", marker=".", label="generation best")
    ax.plot(g, [h["best_so_far"] for h in history], lw=2.2, color="k", label="best so far")
    if start_f is not None and np.isfinite(start_f):
        ax.axhline(start_f, color="0.4", lw=1.0, ls="--", label="start")
    ax.set_yscale("log")
    ax.set_ylabel("eq. (2) fitness (lower is better)")
    walks = [h["best_so_far"] for h in history if h["best_so_far"] < 1e10]
    if walks:
        ax.annotate(f"walks: {walks[-1]:.3g}", (g[-1], walks[-1]), textcoords="offset points", xytext=(-10, 12), ha="right", fontsize=9)
    ax.legend(loc="center right", fontsize=8)
    ax_s.plot(g, [h["sigma"] for h in history], color="tab:red", lw=1.2)
    ax_s.set_ylabel("sigma")
    ax_s.set_xlabel(f"generation ({history[-1]['evaluations']} evaluations, {history[-1]['wall_time'] / 60:.0f} min)")
    fig.savefig(path, dpi=100)
    plt.close(fig)
