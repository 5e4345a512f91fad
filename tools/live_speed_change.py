"""A speed change live and scheduled: the same 0.6 -> 0.3 m/s change, step by step.

    python tools/live_speed_change.py [--switch 10] [--duration 22] [--to 0.3] [--max-speed-rate 0] [--set YAML ...] [--out bench/results/live_speed_change.json]

Runs ``paper`` in ``live_pool`` twice: as ``hydrowalk run`` does with a target schedule
(``target.schedule: [{time: SWITCH, sagittal_speed: TO}]``), and as ``hydrowalk live`` does with
the ``Sagittal speed [m/s]`` slider set to TO at SWITCH. Per gait step it records the mean
character-frame COM speed and the velocity tuner's learned state at the step's end (K_off and
the mean of the sagittal key points, which ``paper`` holds relative to the target) and the foot
placement's sagittal offset Delta_s (``!ImmersedIpm``), and each run's status at its end. With
``--max-speed-rate R`` both runs set ``target.max_speed_rate: R`` (default 0: a jump; ``paper`` has 0.5);
each ``--set`` overlay (as ``hydrowalk run --set``) applies to both runs.
"""

import argparse
import io
import json
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat

from hydrowalk.environment import load_environment
from hydrowalk.live.controls import SAGITTAL
from hydrowalk.live.simulation import LiveOptions, LiveSimulation
from hydrowalk.metrics import character_frame_velocity
from hydrowalk.outputs import write_atomic
from hydrowalk.runner import run_scenario
from hydrowalk.scenario import load_scenario, resolve_resource

CHANNELS = ("time", "gait_phase", "com_velocity", "heading", "learned_velocity_curves", "target", "foot_placement_state")


def per_step(logs: dict) -> list[dict]:
    """One row per finished gait step: its end time, the target, the mean speed, K_off, the curve's mean
    and the foot placement's sagittal offset Delta_s."""
    t = np.asarray(logs["time"])
    index = np.asarray(logs["gait_phase"])[:, 2]
    sagittal, _ = character_frame_velocity(np.asarray(logs["com_velocity"]), np.asarray(logs["heading"]))
    curves, target = np.asarray(logs["learned_velocity_curves"]), np.asarray(logs["target"])
    placement = np.asarray(logs["foot_placement_state"])
    k = (curves.shape[1] - 4) // 2
    rows, start = [], 0
    for end in np.flatnonzero(np.diff(index) != 0) + 1:
        rows.append(
            {
                "step_end": round(float(t[end]), 4),
                "target_sagittal_speed": round(float(target[end - 1, 0]), 4),
                "step_sagittal_speed": round(float(sagittal[start:end].mean()), 4),
                "k_off_sagittal": round(float(curves[end, 2 * k]), 4),
                "curve_mean_sagittal": round(float(curves[end, :k].mean()), 4),
                "delta_s_sagittal": round(float(placement[end, 1]), 4),
            }
        )
        start = end
    return rows


def scheduled(switch: float, duration: float, to: float, rate: float, sets: list[str]) -> tuple[list[dict], str]:
    overlay = f"target: {{max_speed_rate: {rate}, schedule: [{{time: {switch}, sagittal_speed: {to}}}]}}"
    scenario = load_scenario("paper", [f"duration: {duration}", overlay, *sets])
    result = run_scenario(scenario, load_environment(resolve_resource("live_pool", "environments")), progress=False)
    m = result.metrics
    return per_step(result.logs), m["status"] if m["status"] == "ok" else f"{m['status']} at {m['fall_time']} s: {m['reason']}"


def live(switch: float, duration: float, to: float, rate: float, sets: list[str]) -> tuple[list[dict], str]:
    meshcat = Meshcat()
    environment = load_environment(resolve_resource("live_pool", "environments"))
    simulation = LiveSimulation(load_scenario("paper", [f"target: {{max_speed_rate: {rate}}}", *sets]), environment, meshcat, LiveOptions(rate=0.0), io.StringIO())
    kept: dict[str, list] = {key: [] for key in CHANNELS}
    last = [-1.0]
    collect = simulation._collect_steps

    def keep_then_collect() -> None:  # the live run trims its telemetry at every step end
        rows = simulation.built.telemetry.rows
        for i, t in enumerate(rows["time"]):
            if t > last[0]:
                for key in CHANNELS:
                    kept[key].append(rows[key][i])
                last[0] = t
        collect()

    simulation._collect_steps = keep_then_collect
    while simulation.time < duration - 1e-9 and simulation.status == "ok":
        if simulation.time >= switch - 1e-9:
            meshcat.SetSliderValue(SAGITTAL, to)
        simulation.advance()
    return per_step(kept), simulation.status if simulation.status == "ok" else f"{simulation.status} at {simulation.time:.2f} s"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--switch", type=float, default=10.0)
    parser.add_argument("--duration", type=float, default=22.0)
    parser.add_argument("--to", type=float, default=0.3)
    parser.add_argument("--max-speed-rate", type=float, default=0.0)
    parser.add_argument("--set", action="append", default=[], help="a YAML overlay of the diagram, as hydrowalk run --set")
    parser.add_argument("--out", default="bench/results/live_speed_change.json")
    args = parser.parse_args()
    result = {
        "command": f"python tools/live_speed_change.py --switch {args.switch:g} --duration {args.duration:g} --to {args.to:g} --max-speed-rate {args.max_speed_rate:g}"
        + "".join(f" --set '{overlay}'" for overlay in args.set),
        "diagram": "paper",
        "environment": "live_pool",
        "max_speed_rate": args.max_speed_rate,
    }
    for name, run in (("scheduled", scheduled), ("live", live)):
        result[name], result[f"{name}_status"] = run(args.switch, args.duration, args.to, args.max_speed_rate, args.set)
    for name in ("scheduled", "live"):
        after = [row for row in result[name] if row["step_end"] > args.switch]
        lowest = min(after, key=lambda row: row["step_sagittal_speed"])
        result[f"{name}_lowest_step_speed"] = lowest["step_sagittal_speed"]
        print(name, [row["step_sagittal_speed"] for row in after])
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    print(f"wrote {write_atomic(args.out, json.dumps(result, indent=1) + chr(10))}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
