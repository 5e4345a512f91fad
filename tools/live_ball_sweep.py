"""Balls thrown during a live slowdown: does the walk go on?

    python tools/live_ball_sweep.py --ball-speed 2 --times 1.3 1.55 1.8 2.05 2.3 2.55 2.8 3.05 [--change 1.1] [--end 8]
        [--max-speed-rate 0] [--out FILE.json]

The live simulation of ``paper`` in ``live_pool`` (no browser), restarted for each throw time:
``Sagittal speed [m/s]`` set to 0.3 and ``Water height [m]`` to 0.8 from ``--change`` (default
1.1 s), as the browser test does, and one ``Throw ball left`` click (the message the page sends)
at the throw time; each run ends at ``--end`` (default 8 s) or at a fall. ``--max-speed-rate``
sets ``target.max_speed_rate`` (``paper``: 0, a jump). One row per throw: its time, the run's
status and reason, and the lowest step speed after the change.
"""

import argparse
import io
import json
from pathlib import Path

import msgpack
from pydrake.geometry import Meshcat

from hydrowalk.environment import load_environment
from hydrowalk.live.controls import BALL_SPEED, SAGITTAL, THROW, WATER_HEIGHT
from hydrowalk.live.simulation import LiveOptions, LiveSimulation
from hydrowalk.outputs import write_atomic
from hydrowalk.scenario import load_scenario, resolve_resource


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ball-speed", type=float, default=2.0)
    parser.add_argument("--times", type=float, nargs="+", default=[1.3, 1.55, 1.8, 2.05, 2.3, 2.55, 2.8, 3.05])
    parser.add_argument("--change", type=float, default=1.1)
    parser.add_argument("--end", type=float, default=8.0)
    parser.add_argument("--max-speed-rate", type=float, default=0.0)
    parser.add_argument("--out", default="bench/results/live_ball_sweep.json")
    args = parser.parse_args()
    meshcat = Meshcat()
    environment = load_environment(resolve_resource("live_pool", "environments"))
    scenario = load_scenario("paper", [f"target: {{max_speed_rate: {args.max_speed_rate}}}"])
    live = LiveSimulation(scenario, environment, meshcat, LiveOptions(rate=0.0), log := io.StringIO())
    rows = []
    for throw_time in args.times:
        meshcat.SetSliderValue(SAGITTAL, 0.6)
        meshcat.SetSliderValue(WATER_HEIGHT, 0.5)
        meshcat.SetSliderValue(BALL_SPEED, args.ball_speed)
        live.reset()
        log.seek(0)
        log.truncate()
        thrown = False
        while live.time < args.end and live.status == "ok":
            if live.time >= args.change:
                meshcat.SetSliderValue(SAGITTAL, 0.3)
                meshcat.SetSliderValue(WATER_HEIGHT, 0.8)
            if not thrown and live.time >= throw_time:
                meshcat._InjectWebsocketMessage(msgpack.packb({"type": "button", "name": THROW["left"]}))  # as the page sends a click
                thrown = True
            live.advance()
        speeds = [line["step_sagittal_speed"] for line in map(json.loads, log.getvalue().splitlines()) if line["time"] > args.change + 0.6]
        row = {"ball_speed": args.ball_speed, "throw_time": throw_time, "status": live.status, "t": round(live.time, 2), "reason": live.reason}
        rows.append({**row, "balls": live.balls_thrown, "lowest_step_speed": round(min(speeds), 3) if speeds else None})
        print(json.dumps(rows[-1]), flush=True)
    times = " ".join(f"{t:g}" for t in args.times)
    flags = f"--change {args.change:g} --end {args.end:g} --max-speed-rate {args.max_speed_rate:g}"
    result = {"command": f"python tools/live_ball_sweep.py --ball-speed {args.ball_speed:g} --times {times} {flags}", "diagram": "paper", "environment": "live_pool", "rows": rows}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    print(f"wrote {write_atomic(args.out, json.dumps(result, indent=1) + chr(10))}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
