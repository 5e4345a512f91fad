"""``hydrowalk bench``: real-time factors and per-block costs, written to JSON and markdown.

Configurations (each at dt 5e-4 and 1e-3, real-time factor = median of ``repeats`` runs):
- ``bare``: the plant with the same model and contact, standing PD only — the ceiling;
- ``liquid``: the same plus ``LiquidForces``, at water heights 0, 0.5, 1.0 m;
- ``full``: the walking stack (``paper``, else ``coros2010``, when shipped) at those heights;
- ``full_held``: the same stack with its liquid held for the controller's tick
  (``LiquidForces.update_period`` 1e-3) at dt 5e-4 in water (at dt 1e-3 it is ``full``).
The headline is the ratio of the full stack's wall time to the bare plant's. Beside it, the same
ratio of the process's CPU time over the simulated loop: on a machine shared with other work a
run waits for a free core now and then, which lengthens its wall time but not its CPU time.
"""

import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np

from hydrowalk.environment import Environment
from hydrowalk.liquid.medium import Liquid
from hydrowalk.runner import drake_version, run_scenario
from hydrowalk.scenario import list_resources, load_scenario

HEIGHTS = (0.0, 0.5, 1.0)
TIME_STEPS = (5e-4, 1e-3)
HELD_LIQUID = "blocks: {liquid: !LiquidForces {update_period: 0.001}}"
"""Overlay of ``full_held``: the walking stack's liquid held for one controller tick."""


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _environment(height: float) -> Environment:
    return Environment(name=f"water_{height}" if height > 0 else "dry", liquid=Liquid(height=height))


def block_costs(built, context, repeats: int = 200) -> dict[str, float]:
    """Median microseconds to evaluate each block's outputs once its inputs are computed."""
    plant = built.plant
    pc = plant.GetMyMutableContextFromRoot(context)
    x = plant.GetPositionsAndVelocities(pc).copy()
    costs = {}
    for slot, system in built.blocks.items():
        sc = system.GetMyContextFromRoot(context)
        inputs = [system.get_input_port(i) for i in range(system.num_input_ports())]
        outputs = [system.get_output_port(i) for i in range(system.num_output_ports())]
        samples = []
        for _ in range(repeats):
            plant.SetPositionsAndVelocities(pc, x)  # invalidates every state-dependent cache
            for port in inputs:
                if port.HasValue(sc):
                    port.Eval(sc)
            t0 = time.perf_counter()
            for port in outputs:
                port.Eval(sc)
            samples.append(time.perf_counter() - t0)
        costs[slot] = 1e6 * float(np.median(samples))
    return costs


def _rtf(diagram: str, height: float, dt: float, duration: float, repeats: int, extra: list[str]) -> dict:
    scenario = load_scenario(diagram, [f"duration: {duration}", f"plant: {{time_step: {dt}}}", *extra])
    factors, cpu_factors, result = [], [], None
    for _ in range(repeats):
        result = run_scenario(scenario, _environment(height), progress=False)
        factors.append(result.metrics["real_time_factor"] or 0.0)
        cpu_factors.append(result.metrics["sim_time"] / result.cpu_time if result.cpu_time > 0 else 0.0)
    assert result is not None
    entry = {
        "diagram": diagram,
        "water_height": height,
        "time_step": dt,
        "sim_time": result.metrics["sim_time"],
        "status": result.metrics["status"],
        "real_time_factor": statistics.median(factors),
        "real_time_factors": factors,
        "cpu_real_time_factor": statistics.median(cpu_factors),
        "cpu_real_time_factors": cpu_factors,
    }
    if result.built.blocks:
        from pydrake.systems.analysis import Simulator

        sim = Simulator(result.built.diagram)
        entry["block_us"] = block_costs(result.built, sim.get_mutable_context(), repeats=50 if repeats == 1 else 200)
    return entry


def load_average() -> list[float] | None:
    """The machine's 1, 5 and 15 minute load averages (None where the OS has none)."""
    try:
        return [round(x, 2) for x in os.getloadavg()]
    except (AttributeError, OSError):
        return None


def run_performance_bench(quick: bool = False) -> dict:
    load_before = load_average()
    repeats = 1 if quick else 3
    duration = 2.0 if quick else 6.0
    walking = [d for d in ("paper", "coros2010") if d in {p.stem for p in list_resources("diagrams")}]
    rows = []
    for dt in TIME_STEPS:
        rows.append({"config": "bare", **_rtf("standing", 0.0, dt, duration, repeats, [])})
        for h in HEIGHTS:
            rows.append({"config": "liquid", **_rtf("stand_in_water", h, dt, duration, repeats, [])})
        if walking:
            for h in HEIGHTS:
                rows.append({"config": "full", **_rtf(walking[0], h, dt, duration, repeats, [])})
            if dt < 1e-3:
                for h in HEIGHTS[1:]:
                    rows.append({"config": "full_held", **_rtf(walking[0], h, dt, duration, repeats, [HELD_LIQUID])})
    headline, cpu_headline = {}, {}
    for dt in TIME_STEPS:
        bare = next(r for r in rows if r["config"] == "bare" and r["time_step"] == dt)
        for r in rows:
            key = f"{r['config']}_h{r['water_height']}_dt{dt}"
            if r["time_step"] == dt and r["config"] != "bare" and r["real_time_factor"]:
                headline[key] = bare["real_time_factor"] / r["real_time_factor"]
            if r["time_step"] == dt and r["config"] != "bare" and r["cpu_real_time_factor"]:
                cpu_headline[key] = bare["cpu_real_time_factor"] / r["cpu_real_time_factor"]
    return {
        "suite": "performance",
        "cpu": cpu_model(),
        "python": platform.python_version(),
        "drake": drake_version(),
        "quick": quick,
        "load_average": {"before": load_before, "after": load_average()},
        "walking_diagram": walking[0] if walking else None,
        "rows": rows,
        "wall_time_ratio_to_bare": headline,
        "cpu_time_ratio_to_bare": cpu_headline,
    }


def markdown_table(result: dict) -> str:
    lines = [
        f"CPU: {result['cpu']}; Python {result['python']}; drake {result['drake']}; quick={result['quick']}",
        "",
        "| config | diagram | water [m] | dt [s] | real-time factor | wall time / bare | CPU time / bare | status | slowest blocks [µs/eval] |",
        "|---|---|---:|---:|---:|---:|---:|---|---|",
    ]
    for r in result["rows"]:
        key = f"{r['config']}_h{r['water_height']}_dt{r['time_step']}"
        ratio = result["wall_time_ratio_to_bare"].get(key)
        cpu_ratio = result.get("cpu_time_ratio_to_bare", {}).get(key)
        blocks = sorted(r.get("block_us", {}).items(), key=lambda kv: -kv[1])[:3]
        lines.append(
            f"| {r['config']} | {r['diagram']} | {r['water_height']} | {r['time_step']:g} | {r['real_time_factor']:.2f}× | "
            f"{'' if ratio is None else f'{ratio:.2f}'} | {'' if cpu_ratio is None else f'{cpu_ratio:.2f}'} | {r['status']} | "
            f"{', '.join(f'{k} {v:.0f}' for k, v in blocks)} |"
        )
    load = result.get("load_average") or {}
    if load:
        lines.insert(1, f"Load average (1, 5, 15 min) before: {load.get('before')}, after: {load.get('after')} on {os.cpu_count()} CPUs")
    blocks = sorted({b for r in result["rows"] for b in r.get("block_us", {})})
    costed = [r for r in result["rows"] if r.get("block_us")]
    if costed:
        lines += ["", "Per-block cost [µs per evaluation of all its outputs, inputs already computed]:", ""]
        lines.append("| block | " + " | ".join(f"{r['config']} {r['water_height']} m dt {r['time_step']:g}" for r in costed) + " |")
        lines.append("|---|" + "---:|" * len(costed))
        for b in blocks:
            cells = [f"{r['block_us'][b]:.0f}" if b in r["block_us"] else "" for r in costed]
            lines.append(f"| {b} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
