"""How far a random-envelope run's ball and universal joints go past their limits, and how the body
stands while they do.

    python tools/joint_range.py --rng-seed 16 --index 31 --duration 10.9 --samples 10.7 10.9
        [--set YAML ...] [--out FILE.json]

Runs run INDEX of ``hydrowalk envelope --random N --rng-seed S`` (as ``tools/traction_steps.py``)
and prints, for each ball and universal joint, the largest excursion of each coordinate past its
limit in the character file over the run [rad] (the plant holds only the hinges' limits; the
others are held by ``!JointLimits`` where a diagram has it). With ``--samples T0 T1`` it also
prints every 5 ms between T0 and T1: the pelvis's height [m] and heading [rad], the tilt from
upright of the pelvis and the torso [deg] and the coordinates of the back (``pelvis_torso``) and
both hips [rad], each ``(roll, pitch, yaw)`` in its joint frame (docs/MODEL.md).
"""

import argparse
import json
import logging
import math

import numpy as np
from random_run import add_run_arguments, random_run, run_record, started_simulation

from hydrowalk.outputs import write_atomic
from hydrowalk.runner import run_scenario

LIMITED = ("ball", "universal")
SAMPLE_PERIOD = 0.005
"""Spacing of the listed samples [s]."""


def excursions(model, joint_positions: np.ndarray) -> dict[str, list[float]]:
    """Per limited joint, each coordinate's largest distance past its lower or upper limit [rad]."""
    first = min(model.position_slice(j.name).start for j in model.spec.joints)
    out = {}
    for j in model.spec.joints:
        if j.type in LIMITED:
            sl = model.position_slice(j.name)
            q = joint_positions[:, sl.start - first : sl.stop - first]
            past = np.maximum(np.maximum(q - np.asarray(j.upper), np.asarray(j.lower) - q), 0.0).max(axis=0)
            out[j.name] = [round(float(x), 4) for x in past]
    return out


def tilt(plant, context, body) -> float:
    """Angle of the body's z axis from the world's [deg]."""
    return math.degrees(math.acos(min(1.0, max(-1.0, plant.EvalBodyPoseInWorld(context, body).rotation().matrix()[2, 2]))))


def samples(scenario, environment, t0: float, t1: float) -> list[dict]:
    built, simulator = started_simulation(scenario, environment)
    plant, model = built.plant, built.model
    context = plant.GetMyContextFromRoot(simulator.get_context())
    simulator.AdvanceTo(t0)
    rows = []
    for t in np.arange(t0 + SAMPLE_PERIOD, t1 + 1e-9, SAMPLE_PERIOD):
        simulator.AdvanceTo(float(t))
        if built.telemetry.status.status != "ok":
            break
        q = plant.GetPositions(context)
        X = plant.EvalBodyPoseInWorld(context, model.root)
        R = X.rotation().matrix()
        rows.append(
            {
                "time": round(float(t), 4),
                "pelvis_height": round(float(X.translation()[2]), 4),
                "heading": round(math.atan2(R[1, 0], R[0, 0]), 3),
                "pelvis_tilt_deg": round(tilt(plant, context, model.root), 1),
                "torso_tilt_deg": round(tilt(plant, context, model.bodies["torso"]), 1),
                **{name: [round(float(x), 3) for x in q[model.position_slice(name)]] for name in ("pelvis_torso", "l_hip", "r_hip")},
            }
        )
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_run_arguments(parser, duration=60.0)
    parser.add_argument("--samples", type=float, nargs=2, metavar=("T0", "T1"), help="also list the state every 5 ms between T0 and T1 [s]")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    _condition, cell, scenario, environment = random_run(args.rng_seed, args.index, args.duration, args.set)
    result = run_scenario(scenario, environment, progress=False)
    past = excursions(result.built.model, result.logs["joint_positions"])
    for name, values in past.items():
        print(f"{name:>14} past its limits by {values} rad")
    listed = samples(scenario, environment, *args.samples) if args.samples else []
    for row in listed:
        print(" ".join(f"{key} {value}" for key, value in row.items()))
    m = result.metrics
    print(f"status {m['status']} at {m['fall_time']} s: {m['reason']}")
    if args.out:
        command = f"python tools/joint_range.py --rng-seed {args.rng_seed} --index {args.index} --duration {args.duration:g}"
        command += f" --samples {args.samples[0]:g} {args.samples[1]:g}" if args.samples else ""
        write_atomic(args.out, json.dumps({**run_record(command, cell, args.set, m), "past_limits": past, "samples": listed}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
