"""Online-adaptation runs of the paper's controller: speed schedule, pool ramp, liquid changes.

Runs a diagram (with optional ``--set`` overlays), then reports per change time (target-speed
changes of the scenario, liquid schedule changes of the environment, or ``--at`` times) how many
steps after it the step-averaged sagittal COM speed first comes back within ``--tolerance``
(0.05 m/s) of the target in force (``steps_to_recover``) and until 5 steps in a row are
(``steps_to_stay``), besides the usual metrics. On a ramp, ``--at`` may give the
times at which the pelvis crosses ``--x`` positions instead.

    .venv/bin/python tools/paper_adaptation.py diagrams/paper_schedule.yaml --out out/paper/adapt_schedule.json
    .venv/bin/python tools/paper_adaptation.py diagrams/paper_ramp.yaml --x 3 6 14 17 --out out/paper/adapt_ramp.json
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("diagram")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--at", type=float, nargs="*", default=None, help="change times [s]")
    ap.add_argument("--x", type=float, nargs="*", default=None, help="pelvis x positions marking changes (ramps) [m]")
    ap.add_argument("--tolerance", type=float, default=0.05)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()

    from hydrowalk.environment import load_environment
    from hydrowalk.metrics import step_mean_speeds, steps_to_settle, steps_to_within
    from hydrowalk.runner import run_scenario
    from hydrowalk.scenario import load_scenario, resolve_resource

    sc = load_scenario(args.diagram, [f"seed: {args.seed}", *args.set])
    env = load_environment(resolve_resource(sc.environment, "environments", relative_to=Path(sc.source)))
    res = run_scenario(sc, env, progress=False)
    logs, m = res.logs, dict(res.metrics)
    changes: list[tuple[str, float]] = []
    if args.at:
        changes += [(f"t={a}", a) for a in args.at]
    changes += [(f"target {c.sagittal_speed} m/s", c.time) for c in sc.target.schedule if c.sagittal_speed is not None]
    changes += [(f"liquid {c}", c.time) for c in env.liquid.schedule]
    if args.x:
        px = logs["pelvis"][:, 0]
        for x in args.x:
            hit = np.flatnonzero(px >= x)
            if hit.size:
                changes.append((f"x={x} m", float(logs["time"][hit[0]])))
    starts, means, targets = step_mean_speeds(logs)
    m["changes"] = [
        {
            "change": name,
            "time": t,
            "steps_to_recover": steps_to_within(t, starts, means, targets, args.tolerance),
            "steps_to_stay": steps_to_settle(t, starts, means, targets, args.tolerance),
        }
        for name, t in changes
    ]
    m["step_speeds"] = [
        [round(float(a), 3), round(float(b), 4), round(float(c), 3)] for a, b, c in zip(starts, means, targets, strict=True)
    ]
    if "recovery" in logs:
        m["recovery_fraction"] = float(np.mean(logs["recovery"][:, 0] > 0.5))
    Path(args.out).write_text(json.dumps(m, indent=1, default=str))
    print(
        json.dumps(
            {k: m[k] for k in ("status", "fall_time", "reason", "mean_sagittal_speed", "sagittal_speed_error", "changes")}, default=str
        )
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
