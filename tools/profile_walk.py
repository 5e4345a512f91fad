"""Where a walk's wall time goes: cProfile of a diagram's simulated loop, per plant step.

    .venv/bin/python tools/profile_walk.py paper --water-height 1.0 --duration 2
    .venv/bin/python tools/profile_walk.py paper --water-height 1.0 --time-step 1e-3 --json out/profile.json

The diagram is built and its kernels are compiled (a 0.05 s run) before the profiled run, so
the profile holds the run alone (its setup, the loop and the metrics). Printed: plant steps and controller ticks, framework calls
(``Eval``, ``HasValue``, ``SetFromVector``) per plant step, the functions with the most
time of their own, as microseconds per plant step and share of the profiled wall time, the
own time summed by kind (``KINDS``), and the callbacks: every hydrowalk function that Drake's C++
calls (an output's calc, a discrete update, a publish), with its calls per plant step and per
controller tick (``--tick``), its own and cumulative µs per call, and who made the call
(``AdvanceTo``: the simulator itself, for an event or a plant step's input; ``Eval``: a block's
``Eval`` of an input, which computes the upstream output it finds stale). The
profiler adds its own cost to every Python call (roughly doubling it), so read the shares, not
the absolute numbers; `hydrowalk bench` measures speed.
"""

import argparse
import cProfile
import json
import os
import pstats
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from hydrowalk.builder import build_diagram  # noqa: E402
from hydrowalk.environment import Environment  # noqa: E402
from hydrowalk.liquid.medium import Liquid  # noqa: E402
from hydrowalk.runner import run_scenario  # noqa: E402
from hydrowalk.scenario import load_scenario  # noqa: E402

FRAMEWORK_CALLS = ("Eval", "HasValue", "SetFromVector", "get_discrete_state")
KINDS = {
    "simulator": "AdvanceTo's own time: Drake's C++ (the plant's step, event dispatch, cache bookkeeping, the calls into Python)",
    "pydrake": "pydrake methods called from Python (Eval and the C++ it runs, SetFromVector, contact accessors, conversions)",
    "hydrowalk": "hydrowalk's functions, Python and numba kernels",
    "builtins": "numpy and other built-ins called from Python",
    "other": "other Python (numpy's Python layer, the standard library)",
}
"""Kinds of own time in ``own_by_kind``."""


def kind_of(file: str, name: str) -> str:
    """Which of ``KINDS`` a profiled function belongs to."""
    if file == "~":
        return "simulator" if name.endswith(".AdvanceTo>") else "pydrake" if "pydrake" in name else "builtins"
    return "hydrowalk" if "/hydrowalk/" in file else "other"


def callbacks(stats: pstats.Stats, steps: int, ticks: int) -> list[dict]:
    """The hydrowalk functions called from C++ only (``callbacks`` of the module docstring), costliest first."""
    rows = []
    for (file, line, name), (_, calls, own, cumulative, callers) in stats.stats.items():
        if "/hydrowalk/" not in file or not callers or any(caller[0] != "~" for caller in callers):
            continue
        by = {}
        for (_, _, caller), caller_stats in callers.items():
            who = caller.split("'")[1] if "'" in caller else caller
            by[who] = by.get(who, 0.0) + caller_stats[1] / ticks
        rows.append({"function": f"{Path(file).parent.name}/{Path(file).name}:{line}({name})", "calls_per_step": calls / steps,
                     "calls_per_tick": calls / ticks, "own_us_per_call": 1e6 * own / calls, "cumulative_us_per_call": 1e6 * cumulative / calls,
                     "cumulative_us_per_tick": 1e6 * cumulative / ticks, "called_by_per_tick": by})  # fmt: skip
    rows.sort(key=lambda r: -r["cumulative_us_per_tick"])
    return rows


def profile_walk(diagram: str, water_height: float, duration: float, time_step: float, top: int = 25, tick: float = 1e-3) -> dict:
    overlay = [f"duration: {duration}", f"plant: {{time_step: {time_step}}}"]
    environment = Environment(name=f"water_{water_height}" if water_height > 0 else "dry", liquid=Liquid(height=water_height))
    run_scenario(load_scenario(diagram, ["duration: 0.05", f"plant: {{time_step: {time_step}}}"]), environment, progress=False)
    scenario = load_scenario(diagram, overlay)
    built = build_diagram(scenario, environment)
    profiler = cProfile.Profile()
    profiler.enable()
    result = run_scenario(scenario, environment, progress=False, built=built)
    profiler.disable()
    stats = pstats.Stats(profiler)
    sim_time = result.metrics["sim_time"]
    steps = max(round(sim_time / time_step), 1)
    ticks = max(round(sim_time / tick), 1)
    total = stats.total_tt
    rows = []
    for (file, line, name), (_, calls, own, cumulative, _) in stats.stats.items():
        where = name if file == "~" else f"{Path(file).name}:{line}({name})"
        rows.append({"function": where, "calls_per_step": calls / steps, "own_us_per_step": 1e6 * own / steps,
                     "cumulative_us_per_step": 1e6 * cumulative / steps, "own_share": own / total})  # fmt: skip
    rows.sort(key=lambda r: -r["own_us_per_step"])
    by_kind = dict.fromkeys(KINDS, 0.0)
    for (file, _, name), (_, _, own, _, _) in stats.stats.items():
        by_kind[kind_of(file, name)] += 1e6 * own / steps
    framework = {}
    for (_, _, name), (_, calls, _own, _, _) in stats.stats.items():
        for call in FRAMEWORK_CALLS:
            if name.endswith(f".{call}>"):
                framework[call] = framework.get(call, 0.0) + calls / steps
    from hydrowalk.bench.envelope import source_commit

    return {
        "commit": source_commit(),
        "load_average": list(os.getloadavg()),
        "diagram": diagram,
        "water_height": water_height,
        "time_step": time_step,
        "sim_time": sim_time,
        "status": result.metrics["status"],
        "plant_steps": steps,
        "controller_ticks": ticks,
        "profiled_wall_time": total,
        "framework_calls_per_step": framework,
        "own_us_per_step_by_kind": by_kind,
        "top": rows[:top],
        "callbacks": callbacks(stats, steps, ticks),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("diagram", nargs="?", default="paper")
    parser.add_argument("--water-height", type=float, default=1.0)
    parser.add_argument("--duration", type=float, default=2.0)
    parser.add_argument("--time-step", type=float, default=5e-4)
    parser.add_argument("--top", type=int, default=25)
    parser.add_argument("--tick", type=float, default=1e-3, help="the controller's period [s], for the calls per tick")
    parser.add_argument("--json", type=Path, help="also write the result here")
    args = parser.parse_args()
    result = profile_walk(args.diagram, args.water_height, args.duration, args.time_step, args.top, args.tick)
    print(f"{result['diagram']} in {result['water_height']} m, dt {result['time_step']:g}: {result['plant_steps']} plant steps, "
          f"status {result['status']}, profiled wall time {result['profiled_wall_time']:.2f} s")  # fmt: skip
    print("framework calls per plant step: " + ", ".join(f"{k} {v:.1f}" for k, v in result["framework_calls_per_step"].items()))
    total = sum(result["own_us_per_step_by_kind"].values())
    for kind, us in result["own_us_per_step_by_kind"].items():
        print(f"{us:12.1f} {100 * us / total:5.1f}%  {kind}: {KINDS[kind]}")
    print(f"{'own µs/step':>12} {'share':>6} {'calls/step':>10}  function")
    for r in result["top"]:
        print(f"{r['own_us_per_step']:12.1f} {100 * r['own_share']:5.1f}% {r['calls_per_step']:10.2f}  {r['function']}")
    print(f"callbacks from C++ ({result['controller_ticks']} controller ticks):")
    print(f"{'calls/step':>10} {'calls/tick':>10} {'own µs':>7} {'cum µs':>7} {'cum µs/tick':>11}  function  (called by, per tick)")
    for r in result["callbacks"]:
        by = ", ".join(f"{k} {v:.2f}" for k, v in r["called_by_per_tick"].items())
        print(f"{r['calls_per_step']:10.2f} {r['calls_per_tick']:10.2f} {r['own_us_per_call']:7.1f} {r['cumulative_us_per_call']:7.1f} "
              f"{r['cumulative_us_per_tick']:11.1f}  {r['function']}  ({by})")  # fmt: skip
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
