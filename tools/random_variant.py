"""One random-envelope run without its event, or at its event's water height from the start.

    python tools/random_variant.py --rng-seed 17 --index 32 --mode none|new [--diagram paper] [--out FILE.json]

``hydrowalk envelope --random N --rng-seed S`` draws run INDEX's condition from ``(S, I)`` alone;
this runs the same condition (targets, liquid, start seed) for its 60 s with no event (``none``),
or with the water at the event's height from t = 0 and no event (``new``), judged as the envelope
judges a run, and prints (and writes) its metrics: whether a fall after a height change comes
from the change or from the new condition.
"""

import argparse
import json
import logging

from hydrowalk.bench.envelope import random_cell, run_cell, sample_condition
from hydrowalk.outputs import write_atomic

KEYS = ("status", "fall_time", "reason", "sagittal_speed_error", "coronal_speed_error", "mean_sagittal_speed", "recovery_steps", "foot_strikes")
"""The metrics reported."""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rng-seed", type=int, required=True)
    parser.add_argument("--index", type=int, required=True)
    parser.add_argument("--mode", choices=("none", "new"), required=True, help="none: without the event; new: at the event's height from t = 0")
    parser.add_argument("--diagram", default="paper", help="diagram name or file (default paper)")
    parser.add_argument("--out", help="JSON file to write")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    condition = sample_condition(args.rng_seed, args.index)
    if args.mode == "new":
        if condition["event"]["kind"] != "height":
            raise SystemExit(f"random_variant.py: run {args.index} of rng seed {args.rng_seed} has no height change")
        condition["height"] = condition["event"]["height"]
    condition["event"] = {"kind": "none"}
    result = run_cell(random_cell(condition, args.diagram))
    record = {
        "command": f"python tools/random_variant.py --rng-seed {args.rng_seed} --index {args.index} --mode {args.mode} --diagram {args.diagram}",
        "condition": condition,
        "passed": result["passed"],
        **{k: result["metrics"].get(k) for k in KEYS},
    }
    print(json.dumps(record))
    if args.out:
        write_atomic(args.out, json.dumps(record, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
