"""Traction per gait step of one random-envelope run: what the stance foot must push against the drag, and what it gets.

    python tools/traction_steps.py --rng-seed 7 --index 9 [--duration 14] [--log-period 0.01]
        [--samples T0 T1] [--set YAML ...] [--out FILE.json]

Runs run INDEX of ``hydrowalk envelope --random N --rng-seed S`` (the same condition, seed and
overlays; ``--duration`` shorter than its 60 s to look at the start) with telemetry every 10 ms,
and prints one row per gait step:

- ``v``: the step's mean character-frame COM speed [m/s]; ``target``: the step's mean target;
- ``drag``: the liquid's mean sagittal force on the body [N] (negative: backwards);
- ``load``: the mean vertical ground force on both feet [N] (the weight less buoyancy on average);
- ``demand``: -drag / load, the mean friction ratio a steady walk at this speed needs (the mean
  friction must balance the mean drag);
- ``ratio_p90``: the 90th percentile over the step's loaded samples (stance load > 50 N) of the
  stance foot's |friction| / load, to set against the Coulomb limit (the Bip's 0.8);
- ``min_load``: the stance foot's lowest load between phase 0.2 and 0.6 [N];
- ``slip_mm``: how far the loaded stance foot slid along the floor [mm];
- ``pelvis_min``: the pelvis's lowest height [m]; ``knee_max``: the largest |stance knee torque| [N m];
- ``k_off``: the velocity tuner's sagittal K_off at the step end [m/s].

With ``--samples T0 T1`` it also prints (and writes) every telemetry sample between T0 and T1
(``--log-period`` apart): the stance foot's load, friction (world x, y) and position, the
stance hip's three generalized forces and the pelvis height. Each ``--set`` overlay applies to
the diagram, as ``hydrowalk run --set``.
"""

import argparse
import json
import logging

import numpy as np
from random_run import add_run_arguments, random_run, run_record

from hydrowalk.metrics import character_frame_velocity
from hydrowalk.outputs import write_atomic
from hydrowalk.runner import run_scenario

LOADED = 50.0
"""Stance load above which a sample counts for the friction ratio and the slip [N]."""


def per_step(logs: dict, knee_dofs: tuple[int, int]) -> list[dict]:
    """One row per gait step (see the module docstring) from a run's telemetry."""
    t = np.asarray(logs["time"])
    phase = np.asarray(logs["gait_phase"])
    index, stance, phi = phase[:, 2].astype(int), phase[:, 0].astype(int), phase[:, 1]
    heading = np.asarray(logs["heading"])
    sagittal, _ = character_frame_velocity(np.asarray(logs["com_velocity"]), heading)
    c, s = np.cos(heading), np.sin(heading)
    drag = np.asarray(logs["drag_force"]).reshape(len(t), -1, 3).sum(axis=1)
    drag_sagittal = c * drag[:, 0] + s * drag[:, 1]
    load = np.asarray(logs["foot_load"])
    friction = np.hypot(*np.moveaxis(np.asarray(logs["foot_friction"]), 2, 0))
    feet = np.asarray(logs["feet"])
    tau = np.asarray(logs["applied_generalized_force"])
    curves = np.asarray(logs["learned_velocity_curves"])
    k = (curves.shape[1] - 4) // 2
    rows = []
    for step in np.unique(index):
        i = np.flatnonzero(index == step)
        if len(i) < 5:
            continue
        side = stance[i[0]]
        n = load[i, side]
        loaded = n > LOADED
        ratio = friction[i, side][loaded] / n[loaded]
        mid = (phi[i] > 0.2) & (phi[i] < 0.6)
        moved = np.hypot(*np.diff(feet[i, side, :2], axis=0).T)
        rows.append(
            {
                "step": int(step),
                "start": round(float(t[i[0]]), 3),
                "stance": "left" if side == 0 else "right",
                "v": round(float(sagittal[i].mean()), 4),
                "target": round(float(np.asarray(logs["target"])[i, 0].mean()), 4),
                "drag": round(float(drag_sagittal[i].mean()), 1),
                "load": round(float(load[i].sum(axis=1).mean()), 1),
                "demand": round(float(-drag_sagittal[i].mean() / load[i].sum(axis=1).mean()), 3),
                "ratio_p90": round(float(np.percentile(ratio, 90)), 3) if ratio.size else None,
                "min_load": round(float(n[mid].min()), 1) if mid.any() else None,
                "slip_mm": round(float(moved[loaded[1:] & loaded[:-1]].sum() * 1000.0), 1),
                "pelvis_min": round(float(np.asarray(logs["pelvis"])[i, 2].min()), 3),
                "knee_max": round(float(np.abs(tau[i, knee_dofs[side]]).max()), 1),
                "k_off": round(float(curves[i[-1], 2 * k]), 4),
            }
        )
    return rows


def samples(logs: dict, t0: float, t1: float, hip_dofs: tuple[slice, slice]) -> list[dict]:
    """The telemetry samples between ``t0`` and ``t1`` (see the module docstring)."""
    t = np.asarray(logs["time"])
    phase = np.asarray(logs["gait_phase"])
    load, friction, feet = np.asarray(logs["foot_load"]), np.asarray(logs["foot_friction"]), np.asarray(logs["feet"])
    tau, pelvis = np.asarray(logs["applied_generalized_force"]), np.asarray(logs["pelvis"])
    rows = []
    for i in np.flatnonzero((t >= t0) & (t <= t1)):
        side = round(float(phase[i, 0]))
        rows.append(
            {
                "time": round(float(t[i]), 4),
                "stance": "left" if side == 0 else "right",
                "phase": round(float(phase[i, 1]), 3),
                "load": round(float(load[i, side]), 1),
                "friction": [round(float(f), 1) for f in friction[i, side]],
                "foot": [round(float(x), 4) for x in feet[i, side]],
                "hip_torque": [round(float(x), 1) for x in tau[i, hip_dofs[side]]],
                "pelvis_height": round(float(pelvis[i, 2]), 3),
            }
        )
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_run_arguments(parser, duration=60.0)
    parser.add_argument("--log-period", type=float, default=0.01, help="telemetry period [s] (default 0.01)")
    parser.add_argument("--samples", type=float, nargs=2, metavar=("T0", "T1"), help="also list the samples between T0 and T1 [s]")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    _condition, cell, scenario, environment = random_run(args.rng_seed, args.index, args.duration, [f"fall: {{check_period: {args.log_period}}}", *args.set])
    result = run_scenario(scenario, environment, progress=False)
    model = result.built.model
    knee_dofs = tuple(model.velocity_slice(name).start for name in ("l_knee", "r_knee"))
    rows = per_step(result.logs, knee_dofs)
    hip_dofs = tuple(model.velocity_slice(name) for name in ("l_hip", "r_hip"))
    listed = samples(result.logs, *args.samples, hip_dofs) if args.samples else []
    columns = list(rows[0]) if rows else []
    print(" ".join(f"{c:>10}" for c in columns))
    for row in rows:
        print(" ".join(f"{'' if row[c] is None else row[c]:>10}" for c in columns))
    for row in listed:
        print(" ".join(f"{key} {value}" for key, value in row.items()))
    m = result.metrics
    print(f"status {m['status']} at {m['fall_time']} s: {m['reason']}")
    if args.out:
        command = f"python tools/traction_steps.py --rng-seed {args.rng_seed} --index {args.index} --duration {args.duration:g}"
        command += f" --log-period {args.log_period:g}" + (f" --samples {args.samples[0]:g} {args.samples[1]:g}" if args.samples else "")
        summary = {
            **run_record(command, cell, args.set, m),
            "steps": rows,
            "samples": listed,
        }
        write_atomic(args.out, json.dumps(summary, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
