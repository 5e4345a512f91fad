"""Balls thrown during a live slowdown: does the walk go on?

    python tools/live_ball_sweep.py --ball-speed 2 --times 1.3 1.55 1.8 2.05 2.3 2.55 2.8 3.05 [--out FILE.json]

The live simulation of ``paper`` in ``live_pool`` (no browser), restarted for each throw time:
``Sagittal speed [m/s]`` set to 0.3 and ``Water height [m]`` to 0.8 from 1.1 s, as the browser
test does, and one ``Throw ball left`` click (the message the page sends) at the throw time;
each run ends at 8 s or at a fall. One row per throw: its time, the run's status and reason.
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
from hydrowalk.scenario import load_scenario, resolve_resource

CHANGE, END = 1.1, 8.0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ball-speed", type=float, default=2.0)
    parser.add_argument("--times", type=float, nargs="+", default=[1.3, 1.55, 1.8, 2.05, 2.3, 2.55, 2.8, 3.05])
    parser.add_argument("--out", default="bench/results/live_ball_sweep.json")
    args = parser.parse_args()
    meshcat = Meshcat()
    environment = load_environment(resolve_resource("live_pool", "environments"))
    live = LiveSimulation(load_scenario("paper", []), environment, meshcat, LiveOptions(rate=0.0), io.StringIO())
    rows = []
    for throw_time in args.times:
        meshcat.SetSliderValue(SAGITTAL, 0.6)
        meshcat.SetSliderValue(WATER_HEIGHT, 0.5)
        meshcat.SetSliderValue(BALL_SPEED, args.ball_speed)
        live.reset()
        thrown = False
        while live.time < END and live.status == "ok":
            if live.time >= CHANGE:
                meshcat.SetSliderValue(SAGITTAL, 0.3)
                meshcat.SetSliderValue(WATER_HEIGHT, 0.8)
            if not thrown and live.time >= throw_time:
                meshcat._InjectWebsocketMessage(msgpack.packb({"type": "button", "name": THROW["left"]}))  # as the page sends a click
                thrown = True
            live.advance()
        rows.append({"ball_speed": args.ball_speed, "throw_time": throw_time, "status": live.status, "t": round(live.time, 2), "reason": live.reason, "balls": live.balls_thrown})
        print(json.dumps(rows[-1]), flush=True)
    times = " ".join(f"{t:g}" for t in args.times)
    result = {"command": f"python tools/live_ball_sweep.py --ball-speed {args.ball_speed:g} --times {times}", "diagram": "paper", "environment": "live_pool", "rows": rows}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1) + "\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
