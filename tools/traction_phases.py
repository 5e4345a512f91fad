"""Where within a step the stance foot's friction ratio peaks, and what the liquid does there, for one random-envelope run.

    python tools/traction_phases.py --rng-seed 13 --index 6 [--duration 17.5] [--bins 8]
        [--set YAML ...] [--out FILE.json]

Runs run INDEX of ``hydrowalk envelope --random N --rng-seed S`` (the same condition, seed and
overlays as ``tools/traction_steps.py``) with telemetry every 10 ms and prints, per gait step, its
mean speed and demand (-drag / load, as ``tools/traction_steps.py``), the velocity tuner's K_off and
the foot-placement offset Delta_s at the step end, and per phase bin (``--bins`` of phase 0-0.8,
the strike coming at about 0.8):

- ``ratio``: the stance foot's mean forward friction over its mean load; ``friction_x``: that
  friction [N];
- ``load``: the mean vertical ground force on both feet [N];
- ``drag_x``, ``drag_z``: the liquid's mean drag on the whole body, forward (heading frame) and
  vertical [N]; ``swing_x``: the part of ``drag_x`` on the swing leg (thigh, shank, foot, toes);
- ``v``: the COM's mean forward speed; ``com_z``: its mean height [m].

The printed table lists the ratio and the load per bin; the JSON holds every column.
"""

import argparse
import itertools
import json
import logging

import numpy as np
from random_run import add_run_arguments, random_run, run_record

from hydrowalk.outputs import write_atomic
from hydrowalk.runner import run_scenario

LEGS = (("l_upper_leg", "l_lower_leg", "l_foot", "l_toes"), ("r_upper_leg", "r_lower_leg", "r_foot", "r_toes"))
"""The bodies of each leg (left, right) whose drag counts as the swing leg's."""


def per_step(logs: dict, body_names: list[str], bins: int) -> list[dict]:
    """One row per gait step (see the module docstring) from a run's telemetry."""
    t = np.asarray(logs["time"])
    phase = np.asarray(logs["gait_phase"])
    index, stance, phi = phase[:, 2].astype(int), phase[:, 0].astype(int), phase[:, 1]
    heading = np.asarray(logs["heading"])
    c, s = np.cos(heading), np.sin(heading)
    velocity = np.asarray(logs["com_velocity"])
    forward = c * velocity[:, 0] + s * velocity[:, 1]
    drag = np.asarray(logs["drag_force"]).reshape(len(t), -1, 3)
    drag_x = c[:, None] * drag[..., 0] + s[:, None] * drag[..., 1]
    legs = [np.array([body_names.index(n) for n in leg]) for leg in LEGS]
    load = np.asarray(logs["foot_load"])
    friction = np.asarray(logs["foot_friction"])
    friction_x = c[:, None] * friction[..., 0] + s[:, None] * friction[..., 1]
    com_z = np.asarray(logs["com"])[:, 2]
    curves = np.asarray(logs["learned_velocity_curves"])
    k = (curves.shape[1] - 4) // 2
    placement = np.asarray(logs["foot_placement_state"])
    edges = np.linspace(0.0, 0.8, bins + 1)
    rows = []
    for step in np.unique(index):
        i = np.flatnonzero(index == step)
        if len(i) < 5:
            continue
        side = stance[i[0]]
        swing_leg = legs[1 - side]
        total_load = load[i].sum(axis=1).mean()
        row = {
            "step": int(step),
            "start": round(float(t[i[0]]), 3),
            "stance": "left" if side == 0 else "right",
            "v": round(float(forward[i].mean()), 4),
            "target": round(float(np.asarray(logs["target"])[i, 0].mean()), 4),
            "demand": round(float(-drag_x[i].sum(axis=1).mean() / total_load), 3),
            "k_off": round(float(curves[i[-1], 2 * k]), 4),
            "delta_s": round(float(placement[i[-1], 1]), 4),
            "bins": [],
        }
        for a, b in itertools.pairwise(edges):
            m = i[(phi[i] >= a) & (phi[i] < b)]
            if not m.size:
                row["bins"].append(None)
                continue
            n = load[m, side].mean()
            row["bins"].append(
                {
                    "phase": round(float(a), 3),
                    "ratio": round(float(friction_x[m, side].mean() / n), 3) if n > 1.0 else None,
                    "friction_x": round(float(friction_x[m, side].mean()), 1),
                    "load": round(float(load[m].sum(axis=1).mean()), 1),
                    "drag_x": round(float(drag_x[m].sum(axis=1).mean()), 1),
                    "swing_x": round(float(drag_x[m][:, swing_leg].sum(axis=1).mean()), 1),
                    "drag_z": round(float(drag[m][:, :, 2].sum(axis=1).mean()), 1),
                    "v": round(float(forward[m].mean()), 3),
                    "com_z": round(float(com_z[m].mean()), 4),
                }
            )
        rows.append(row)
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_run_arguments(parser, duration=60.0)
    parser.add_argument("--bins", type=int, default=8, help="phase bins over 0-0.8 (default 8)")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    _condition, cell, scenario, environment = random_run(
        args.rng_seed, args.index, args.duration, ["fall: {check_period: 0.01}", *args.set]
    )
    result = run_scenario(scenario, environment, progress=False)
    # The liquid block lists the character's bodies in the character file's order (docs/LIQUID.md).
    rows = per_step(result.logs, list(result.built.model.body_names()), args.bins)
    print(f"{'step':>4} {'start':>6} {'v':>5} {'demand':>6} {'k_off':>6} {'delta_s':>7} | ratio per phase bin | load per phase bin [N]")
    for r in rows:
        ratio = " ".join("  -  " if b is None or b["ratio"] is None else f"{b['ratio']:5.2f}" for b in r["bins"])
        load = " ".join("  - " if b is None else f"{b['load']:4.0f}" for b in r["bins"])
        print(f"{r['step']:4d} {r['start']:6.2f} {r['v']:5.2f} {r['demand']:6.3f} {r['k_off']:6.3f} {r['delta_s']:7.3f} | {ratio} | {load}")
    m = result.metrics
    print(f"status {m['status']} at {m['fall_time']} s: {m['reason']}")
    if args.out:
        command = f"python tools/traction_phases.py --rng-seed {args.rng_seed} --index {args.index} --duration {args.duration:g} --bins {args.bins}"
        summary = {
            **run_record(command, cell, args.set, m),
            "steps": rows,
        }
        write_atomic(args.out, json.dumps(summary, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
