"""Per gait step of one random-envelope run: its velocity against the target, averaged two ways.

    python tools/push_recovery_steps.py --rng-seed 12 --index 17 [--from 38] [--set YAML] [--out FILE.json]

Runs run INDEX of ``hydrowalk envelope --random N --rng-seed S`` for 60 s (its condition, seed,
overlays and ball) and prints, for every step starting at or after ``--from`` seconds:

- ``sagittal``, ``coronal``: the step's mean character-frame COM velocity [m/s];
- ``error``: the norm of the step's mean velocity minus the target (what ``steps_to_recover``
  compares with its 0.05 m/s) [m/s];
- ``mean_norm``: the step's mean of the instantaneous |v - v_d|, which also counts the gait's own
  sway within the step [m/s];
- ``coronal_sway``: the largest |coronal velocity - its step mean| [m/s];
- ``target``: the sagittal target at the step's start [m/s];
- ``recovery``: 1 if the velocity tuner ran the step as a recovery step;
- ``min_load``: the stance foot's lowest load over the middle half of the step [N].

``--set`` overlays the run's diagram (repeatable), for a trial of a setting.
"""

import argparse
import json
import logging
from pathlib import Path

import numpy as np
from random_run import random_run

from hydrowalk.bench.envelope import RANDOM_DURATION
from hydrowalk.metrics import character_frame_velocity
from hydrowalk.outputs import write_atomic
from hydrowalk.runner import run_scenario
from hydrowalk.targets import commanded_target, target_at


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rng-seed", type=int, required=True)
    parser.add_argument("--index", type=int, required=True)
    parser.add_argument("--from", dest="start", type=float, default=0.0, help="first step start listed [s] (default 0)")
    parser.add_argument("--set", action="append", default=[], metavar="YAML", help="overlay on the run's diagram (repeatable)")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    _condition, cell, scenario, environment = random_run(args.rng_seed, args.index, RANDOM_DURATION, args.set)
    result = run_scenario(scenario, environment, progress=False)
    logs = result.logs
    t = logs["time"]
    sagittal, coronal = character_frame_velocity(logs["com_velocity"], logs["heading"])
    target = np.array([target_at(commanded_target(scenario), float(x)) for x in t])
    error = np.stack([sagittal - target[:, 0], coronal - target[:, 1]], axis=1)
    steps = logs["gait_phase"][:, 2]
    stance, phase = logs["gait_phase"][:, 0].astype(int), logs["gait_phase"][:, 1]
    stance_load = logs["foot_load"][np.arange(len(t)), stance]
    middle = (phase > 0.25) & (phase < 0.75)
    rows = []
    for step in np.unique(steps):
        i = steps == step
        if i.sum() < 5 or t[i][0] < args.start:
            continue
        rows.append(
            {
                "step": int(step),
                "start": round(float(t[i][0]), 3),
                "sagittal": round(float(sagittal[i].mean()), 4),
                "coronal": round(float(coronal[i].mean()), 4),
                "error": round(float(np.hypot(*error[i].mean(axis=0))), 4),
                "mean_norm": round(float(np.hypot(error[i, 0], error[i, 1]).mean()), 4),
                "coronal_sway": round(float(np.abs(coronal[i] - coronal[i].mean()).max()), 4),
                "target": round(float(target[i][0, 0]), 3),
                "recovery": int(logs["recovery"][i].max() > 0.5),
                "min_load": round(float(stance_load[i & middle].min()), 1) if (i & middle).any() else None,
            }
        )
    columns = list(rows[0]) if rows else []
    print(" ".join(f"{c:>12}" for c in columns))
    for row in rows:
        print(" ".join(f"{'-' if row[c] is None else row[c]:>12}" for c in columns))
    m = result.metrics
    print(f"status {m['status']}; pushes {m['pushes']}")
    if args.out:
        summary = {
            "command": f"python tools/push_recovery_steps.py --rng-seed {args.rng_seed} --index {args.index} --from {args.start:g}"
            + "".join(f" --set '{o}'" for o in args.set),
            "condition": dict(cell.labels),
            "status": m["status"],
            "pushes": m["pushes"],
            "steps": rows,
        }
        write_atomic(args.out, json.dumps(summary, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
