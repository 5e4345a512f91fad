"""Per-block cost mid-walk, for comparing two versions of the code on the same machine state.

    .venv/bin/python tools/block_costs.py --json out/costs.json
    .venv/bin/python tools/block_costs.py --code /tmp/old_checkout --label COMMIT --json out/old.json

Builds ``paper.yaml`` in ``--water-height`` m of water (default 1.0), walks it to ``--time``
(default 1 s) and writes ``hydrowalk.bench.performance.block_costs`` (µs to evaluate all of a
block's outputs once its inputs are computed, median of ``--repeats``) and ``plant_inputs_us``
(µs to evaluate the plant's force inputs after a state change: what one plant step asks of the
Python blocks) with the commit of the code measured, and the CPU and wall time of the walk to ``--time``
(``walk_cpu_s``, ``walk_wall_s``: the whole diagram, controller ticks and plant steps), and the wall time of its
first 20 ms (``first_ticks_wall_ms``). ``--code`` imports hydrowalk from another checkout (e.g. ``git archive COMMIT |
tar -x -C DIR``), so that runs of two versions can alternate a few seconds apart: a change of a
few µs is then not lost in the drift of a shared machine between two full benches.
``--profile SLOT`` also prints a cProfile of that block's output evaluations alone (its inputs
computed outside the profiled part), the functions with the most own time per evaluation.
"""

import argparse
import json
import sys
import time
from pathlib import Path

FIRST_TICKS = 0.02
"""The walk's first simulated seconds timed on their own (``first_ticks_wall_ms``) [s]: a step's first ticks, where a
kernel that the warm-up did not load is loaded from numba's cache (or compiled)."""


def plant_inputs_cost(built, context, repeats: int) -> float:
    """Median µs to evaluate the plant's ``applied_generalized_force`` and ``applied_spatial_force``
    inputs after a change of its state: what a plant step asks of the Python blocks (the liquid and
    what it reads; the controller's latched torque stays cached)."""
    import time

    import numpy as np

    plant = built.plant
    pc = plant.GetMyMutableContextFromRoot(context)
    x = plant.GetPositionsAndVelocities(pc).copy()
    ports = [port for port in (plant.get_applied_generalized_force_input_port(), plant.get_applied_spatial_force_input_port()) if port.HasValue(pc)]
    samples = []
    for _ in range(repeats):
        plant.SetPositionsAndVelocities(pc, x)
        t0 = time.perf_counter()
        for port in ports:
            port.Eval(pc)
        samples.append(time.perf_counter() - t0)
    return 1e6 * float(np.median(samples))


def profile_block(built, context, slot: str, repeats: int, top: int = 25) -> None:
    """Print cProfile's own time per evaluation of all of block ``slot``'s outputs, at the state of ``context``."""
    import cProfile
    import pstats

    plant = built.plant
    pc = plant.GetMyMutableContextFromRoot(context)
    x = plant.GetPositionsAndVelocities(pc).copy()
    system = dict(built.blocks)[slot]
    sc = system.GetMyContextFromRoot(context)
    inputs = [system.get_input_port(i) for i in range(system.num_input_ports())]
    outputs = [system.get_output_port(i) for i in range(system.num_output_ports())]
    profiler = cProfile.Profile()
    for _ in range(repeats):
        plant.SetPositionsAndVelocities(pc, x)
        for port in inputs:
            if port.HasValue(sc):
                port.Eval(sc)
        profiler.enable()
        for port in outputs:
            port.Eval(sc)
        profiler.disable()
    stats = pstats.Stats(profiler).stats
    rows = sorted(((tt, nc, f) for f, (cc, nc, tt, ct, callers) in stats.items()), reverse=True)
    print(f"{slot}: own µs per evaluation of all outputs (profiled), calls per evaluation")
    for tt, nc, (file, line, name) in rows[:top]:
        print(f"{1e6 * tt / repeats:8.2f} µs {nc / repeats:6.2f}  {Path(file).name}:{line}({name})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--code", type=Path, default=Path(__file__).resolve().parents[1], help="checkout to import hydrowalk from")
    parser.add_argument("--water-height", type=float, default=1.0)
    parser.add_argument("--time", type=float, default=1.0, help="walk this long before measuring [s]")
    parser.add_argument("--repeats", type=int, default=1000)
    parser.add_argument("--label", help="the commit of --code when it is not a git checkout (e.g. an archive)")
    parser.add_argument("--json", type=Path, help="also write the result here")
    parser.add_argument("--profile", action="append", default=[], metavar="SLOT", help="also print a cProfile of this block's outputs")
    args = parser.parse_args()
    sys.path.insert(0, str(args.code.resolve()))

    from hydrowalk.bench.envelope import source_commit
    from hydrowalk.bench.performance import block_costs
    from hydrowalk.builder import build_diagram
    from hydrowalk.environment import Environment
    from hydrowalk.liquid.medium import Liquid
    from hydrowalk.runner import simulator_at_start
    from hydrowalk.scenario import load_scenario

    h = args.water_height
    scenario = load_scenario("paper", [f"duration: {args.time + 0.5}"])
    built = build_diagram(scenario, Environment(name=f"water_{h}" if h > 0 else "dry", liquid=Liquid(height=h)))
    simulator = simulator_at_start(built, scenario)
    context = simulator.get_mutable_context()
    cpu0, wall0 = time.process_time(), time.perf_counter()
    simulator.AdvanceTo(FIRST_TICKS)
    first_wall = time.perf_counter() - wall0
    simulator.AdvanceTo(args.time)
    walk_cpu, walk_wall = time.process_time() - cpu0, time.perf_counter() - wall0
    for slot in args.profile:
        profile_block(built, context, slot, args.repeats)
    result = {
        "commit": source_commit() or args.label,
        "code": str(args.code.resolve()),
        "walk": f"paper.yaml in {h} m, dt {built.plant.time_step():g}, at t = {args.time} s",
        "repeats": args.repeats,
        "block_us": block_costs(built, context, repeats=args.repeats),
        "plant_inputs_us": plant_inputs_cost(built, context, args.repeats),
        "walk_cpu_s": walk_cpu,
        "walk_wall_s": walk_wall,
        "first_ticks_wall_ms": 1e3 * first_wall,
    }
    for block, us in sorted(result["block_us"].items(), key=lambda kv: -kv[1]):
        print(f"{us:8.1f} µs  {block}")
    print(f"{result['plant_inputs_us']:8.1f} µs  the plant's force inputs after a state change")
    print(f"{walk_cpu:8.2f} s   CPU time of the walk to t = {args.time} s ({walk_wall:.2f} s wall)")
    print(f"{1e3 * first_wall:8.1f} ms  wall time of its first {1e3 * FIRST_TICKS:g} ms (where kernels not loaded by the warm-up load)")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
