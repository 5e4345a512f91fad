"""Achieved real-time rate of ``hydrowalk live`` (no browser needed: Meshcat serves, nobody watches).

    python tools/live_rate.py [--heights 0.5 1.0] [--duration 10] [--out bench/results/live_rate.json]

For each water height: the live simulation of ``paper`` in ``live_pool`` at that height, run at
``--rate 0`` (as fast as possible) for ``--duration`` simulated seconds; the rate is simulated
time over wall time of the run (the build and a ``--warm-up`` of 1.5 s simulated, then a Reset,
excluded: the first steps compile numba kernels). The machine's load average is recorded beside
it: the rate is shared with whatever else runs.
"""

import argparse
import dataclasses
import io
import json
import os
import platform
import subprocess
import time
from pathlib import Path

from pydrake.geometry import Meshcat

from hydrowalk.environment import load_environment
from hydrowalk.live.simulation import LiveOptions, LiveSimulation
from hydrowalk.scenario import load_scenario, resolve_resource


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--heights", type=float, nargs="+", default=[0.5, 1.0])
    parser.add_argument("--duration", type=float, default=10.0)
    parser.add_argument("--warm-up", type=float, default=1.5, help="simulated time run and reset before timing [s]")
    parser.add_argument("--out", default="bench/results/live_rate.json")
    args = parser.parse_args()
    meshcat = Meshcat()
    rows = []
    for height in args.heights:
        environment = load_environment(resolve_resource("live_pool", "environments"))
        environment.liquid = dataclasses.replace(environment.liquid, height=height)
        log = io.StringIO()
        simulation = LiveSimulation(load_scenario("paper", []), environment, meshcat, LiveOptions(rate=0.0, duration=args.duration), log)
        # Untimed: the first steps compile the kernels of the blocks' discrete updates (numba), once per process.
        while simulation.time < args.warm_up:
            simulation.advance()
        simulation.reset()
        simulation.total_time = 0.0
        log.seek(0)
        log.truncate()
        load_before = os.getloadavg()[0]
        t0 = time.perf_counter()
        simulation.run()
        wall = time.perf_counter() - t0
        steps = [json.loads(line) for line in log.getvalue().splitlines()]
        rows.append(
            {
                "water_height": height,
                "sim_time": simulation.total_time,
                "wall_time": wall,
                "real_time_rate": simulation.total_time / wall,
                "status": simulation.status,
                "steps": len(steps),
                "load_average_1min": [load_before, os.getloadavg()[0]],
                "uptime": subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip(),
            }
        )
        print(json.dumps(rows[-1]), flush=True)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    heights = " ".join(f"{h:g}" for h in args.heights)
    result = {"command": f"python tools/live_rate.py --heights {heights} --duration {args.duration:g} --warm-up {args.warm_up:g}",
              "cpu": platform.processor() or platform.machine(), "cores": os.cpu_count(), "diagram": "paper", "environment": "live_pool",
              "rate_requested": 0, "rows": rows}  # fmt: skip
    out.write_text(json.dumps(result, indent=1) + "\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
