"""Acceptance runs of the shipped diagrams (60 s, seeds 0-2), in parallel, cached per run, written to JSON and a table.

Suites:
  coros2010  coros2010.yaml on dry ground at 0.3 / 0.6 / 0.9 m/s, coronal +-0.1 m/s at
             0.6 m/s, and the 0.3 -> 0.9 -> 0.5 m/s schedule (coros2010_schedule.yaml)
  heights    paper.yaml at 0.6 m/s in 0, 0.25, 0.5, 0.75 and 1.0 m of water
  start      walking off from standing still, coros2010_start.yaml (dry) and
             paper_start.yaml (0.5 m of water)
  speeds     paper.yaml at sagittal targets 0.2-0.8 m/s in 0, 0.25, 0.5, 0.75 and 1.0 m of
             water and 1.0 m/s below the knee (0 and 0.25 m), each walking off at 0.6 m/s and ramping
             to its target as the envelope's cells do (hydrowalk.bench.envelope.approach)
  liquid     paper_liquid.yaml at 0.6 m/s in 0.5 m of water that turns 1.5x denser at 10 s
             (schedule_density), 3x more viscous at 10 s (schedule_viscosity), or both, at 5 and
             10 s (schedule_liquid: drag x4.5)

    .venv/bin/python tools/acceptance.py coros2010 --workers 2
    .venv/bin/python tools/acceptance.py heights --workers 2
    .venv/bin/python tools/acceptance.py start
    .venv/bin/python tools/acceptance.py liquid --workers 2
    .venv/bin/python tools/acceptance.py speeds --workers 2 --only "water 0.75 m"

Each finished run is kept in ``--cache`` under the fingerprint of what decides it (the package's
code and data, the checkout's diagrams, environments and controllers, the files of any
``directory:`` a ``--set`` names, and the run's own settings), so a changed controller or trial
grid runs again instead of reusing a stale result; each result records that fingerprint and the
commit it ran from. The summary goes to bench/results/acceptance_<suite>.{json,md}. A trial
(``--set`` overlays with ``--tag NAME``, and ``--only TEXT`` to run a subset) has its own cache
and goes to bench/results/trials/ (ignored by git).
"""

import argparse
import hashlib
import json
import re
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

SEEDS = (0, 1, 2)
KEYS = (
    "status",
    "fall_time",
    "reason",
    "mean_sagittal_speed",
    "sagittal_speed_error",
    "coronal_speed_error",
    "lateral_drift",
    "max_swing_foot_height",
    "recovery_steps",
    "real_time_factor",
)


def suite_runs(suite: str, duration: float) -> list[dict]:
    runs = []
    if suite == "coros2010":
        for v in (0.3, 0.6, 0.9):
            runs += [
                {
                    "name": f"dry {v} m/s",
                    "diagram": "coros2010",
                    "environment": "dry",
                    "set": [f"target: {{sagittal_speed: {v}}}"],
                    "seed": s,
                }
                for s in SEEDS
            ]
        for c in (-0.1, 0.1):
            runs += [
                {
                    "name": f"coronal {c:+} m/s",
                    "diagram": "coros2010",
                    "environment": "dry",
                    "set": [f"target: {{sagittal_speed: 0.6, coronal_speed: {c}}}"],
                    "seed": s,
                }
                for s in SEEDS
            ]
        runs += [{"name": "schedule 0.3-0.9-0.5", "diagram": "coros2010_schedule", "environment": "", "set": [], "seed": s} for s in SEEDS]
    elif suite == "heights":
        for h in (0.0, 0.25, 0.5, 0.75, 1.0):
            env = "dry" if h == 0 else f"water_{h}"
            runs += [
                {"name": f"water {h} m", "diagram": "paper", "environment": env, "set": ["target: {sagittal_speed: 0.6}"], "seed": s}
                for s in SEEDS
            ]
    elif suite == "speeds":
        from hydrowalk.bench.envelope import approach

        for h in (0.0, 0.25, 0.5, 0.75, 1.0):
            env = "dry" if h == 0 else f"water_{h}"
            speeds = (0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8) + ((1.0,) if h <= 0.25 else ())
            runs += [
                {"name": f"water {h} m at {v} m/s", "diagram": "paper", "environment": env, "set": [approach(v)], "seed": s}
                for v in speeds
                for s in SEEDS
            ]
    elif suite == "start":
        for diagram in ("coros2010_start", "paper_start"):
            runs += [{"name": f"{diagram} from standing", "diagram": diagram, "environment": "", "set": [], "seed": s} for s in SEEDS]
    elif suite == "liquid":
        for env, what in (("schedule_density", "density x1.5"), ("schedule_viscosity", "viscosity x3"), ("schedule_liquid", "density x1.5 then viscosity x3")):
            runs += [{"name": f"0.5 m, {what}", "diagram": "paper_liquid", "environment": env, "set": [], "seed": s} for s in SEEDS]
    else:
        raise SystemExit(f"acceptance.py: suite {suite!r}; allowed: coros2010, heights, speeds, start, liquid")
    for r in runs:
        r["duration"] = duration
    return runs


def name_matches(name: str, text: str) -> bool:
    """Whether ``text`` occurs in ``name`` and does not end inside a number: "water 0.2" picks
    "water 0.2 m at 0.6 m/s" but not "water 0.25 m ..."; "" picks every name."""
    inside_number = r"(?!\.?\d)" if text[-1:].isdigit() else r"(?!\d)"
    return re.search(re.escape(text) + inside_number, name) is not None


def trial_directories(overlays: list[str]) -> list[Path]:
    """The folders that ``--set`` overlays name as ``directory: PATH`` (a trial grid of variant files)."""
    return [Path(m) for text in overlays for m in re.findall(r"directory:\s*([^,}\s]+)", text)]


def run_fingerprint(run: dict, code: str) -> str:
    """Short SHA-256 of the code fingerprint, the run's settings and the files of its trial directories."""
    from hydrowalk.bench.envelope import code_fingerprint

    files = sorted(f for d in trial_directories(run["set"]) for f in Path(d).glob("*.yaml"))
    h = hashlib.sha256(code.encode() + json.dumps(run, sort_keys=True).encode())
    if files:
        h.update(code_fingerprint(files).encode())
    return h.hexdigest()[:12]


def run_one(run: dict) -> dict:
    import logging

    from hydrowalk.environment import load_environment
    from hydrowalk.metrics import step_mean_speeds, steps_to_within
    from hydrowalk.runner import run_scenario
    from hydrowalk.scenario import load_scenario, resolve_resource

    logging.getLogger("drake").setLevel(logging.ERROR)
    sc = load_scenario(run["diagram"], [f"duration: {run['duration']}", f"seed: {run['seed']}", *run["set"]])
    env_name = run["environment"] or sc.environment
    env = load_environment(resolve_resource(env_name, "environments", relative_to=Path(sc.source)))
    res = run_scenario(sc, env, progress=False)
    m, logs = res.metrics, res.logs
    out = {k: m.get(k) for k in KEYS}
    steps = logs["gait_phase"][:, 2] if "gait_phase" in logs else np.zeros(0)
    strikes = np.flatnonzero(np.diff(steps) > 0)
    if strikes.size > 2:
        out["mean_step_time"] = float(np.mean(np.diff(logs["time"][strikes + 1])))
    out["step_time_T"] = float(res.built.blocks["gait_phase"].step_time) if "gait_phase" in res.built.blocks else None
    changes = [c.time for c in sc.target.schedule if c.sagittal_speed is not None and c.time > 0]
    if changes:
        starts, means, targets = step_mean_speeds(logs)
        out["steps_to_settle"] = [steps_to_within(t, starts, means, targets) for t in changes]
        # Against the schedule's own value (no ramp): what "settles within 5 steps of each switch" asks.
        out["steps_to_scheduled"] = [c["steps_to_within"] for c in m["schedule_settling"]]
        out["steps_to_stay"] = [c["steps_to_settle"] for c in m["schedule_settling"]]
    elif m["liquid_settling"]:
        # A liquid change under a constant target: the ramped and the scheduled speed are the same.
        out["steps_to_settle"] = out["steps_to_scheduled"] = [c["steps_to_within"] for c in m["liquid_settling"]]
        out["steps_to_stay"] = [c["steps_to_settle"] for c in m["liquid_settling"]]
    return {**run, "metrics": out}


def table(results: list[dict]) -> str:
    lines = [
        "| run | seed | status | fall [s] | mean speed [m/s] | speed error | coronal error | drift [m] | step time / T | swing lift [m] | first step within 0.05 m/s (ramped target) | first step within 0.05 m/s (scheduled speed) | first of 5 steps in a row within (scheduled) |",
        "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---|---|---|",
    ]
    for r in results:
        m = r["metrics"]
        f = lambda x, d=3: "" if x is None else f"{x:.{d}f}"  # noqa: E731
        ratio = m["mean_step_time"] / m["step_time_T"] if m.get("mean_step_time") and m.get("step_time_T") else None
        lines.append(
            f"| {r['name']} | {r['seed']} | {m['status']} | {f(m['fall_time'], 2)} | {f(m['mean_sagittal_speed'])} | {f(m['sagittal_speed_error'])} | "
            f"{f(m['coronal_speed_error'])} | {f(m['lateral_drift'], 2)} | {f(ratio, 2)} | {f(m['max_swing_foot_height'], 2)} | {m.get('steps_to_settle', '')} | {m.get('steps_to_scheduled', '')} | {m.get('steps_to_stay', '')} |"
        )
    return "\n".join(lines)


SPEED_TOLERANCE = 0.04
"""The speeds suite passes a run with no fall and |mean sagittal speed - target| <= 0.04 m/s (the paper's claim)."""


def speeds_summary(results: list[dict]) -> str:
    """Per height, the targets every seed held (no fall, error within SPEED_TOLERANCE) and the runs that did not."""

    def held(m: dict) -> bool:
        return m["status"] == "ok" and m["sagittal_speed_error"] is not None and m["sagittal_speed_error"] <= SPEED_TOLERANCE

    rows: dict[str, dict[str, list[dict]]] = {}  # "water H m" -> "V m/s" -> runs, in suite order
    for r in results:
        height, speed = r["name"].split(" at ")
        rows.setdefault(height, {}).setdefault(speed, []).append(r)
    lines = [f"Held (no fall, speed error <= {SPEED_TOLERANCE} m/s, every seed run):", ""]
    for height, cells in rows.items():
        kept = [v for v, rs in cells.items() if all(held(x["metrics"]) for x in rs)]
        lost = [
            f"{v} seed {x['seed']} ({x['metrics']['status']}, {x['metrics']['fall_time'] or x['metrics']['sagittal_speed_error']:.3g})"
            for v, rs in cells.items()
            for x in rs
            if not held(x["metrics"])
        ]
        lines.append(f"- {height}: {', '.join(kept) or 'none'}" + (f"; not held: {'; '.join(lost)}" if lost else ""))
    lines += ["", f"{sum(held(r['metrics']) for r in results)}/{len(results)} runs held."]
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("suite", choices=["coros2010", "heights", "speeds", "start", "liquid"])
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--cache", default="bench/acceptance_cache")
    ap.add_argument("--set", action="append", default=[], metavar="YAML", help="overlay applied to every run (a trial; results go to --tag)")
    ap.add_argument("--only", default="", metavar="TEXT", help="run only the runs whose name contains TEXT (not ending inside a number: 'water 0.2' skips 'water 0.25')")
    ap.add_argument("--tag", default="", help="name of this trial: cache and results get the suffix _TAG")
    ap.add_argument("--seeds", type=int, nargs="+", default=list(SEEDS), help=f"seeds to run (default {' '.join(map(str, SEEDS))})")
    args = ap.parse_args()
    if (args.set or args.only or tuple(args.seeds) != SEEDS) and not args.tag:
        raise SystemExit("acceptance.py: --set, --only and --seeds need --tag NAME, so a trial or a subset never overwrites the shipped results")
    if not set(args.seeds) <= set(SEEDS):
        raise SystemExit(f"acceptance.py: --seeds {' '.join(map(str, args.seeds))}; allowed: {' '.join(map(str, SEEDS))}")
    suffix = f"_{args.tag}" if args.tag else ""
    cache = ROOT / args.cache / f"{args.suite}{suffix}"
    cache.mkdir(parents=True, exist_ok=True)
    runs = [r for r in suite_runs(args.suite, args.duration) if name_matches(r["name"], args.only) and r["seed"] in args.seeds]
    for r in runs:
        r["set"] = [*r["set"], *args.set]
    from hydrowalk.bench.envelope import code_fingerprint, source_commit

    for d in trial_directories(args.set):
        if not any(d.glob("*.yaml")):
            raise SystemExit(f"acceptance.py: --set names directory {d}, which holds no .yaml files")
    code, commit = code_fingerprint(), source_commit()
    for r in runs:
        r["fingerprint"] = run_fingerprint(r, code)
    key = lambda r: f"{r['name']}_{r['seed']}_{r['fingerprint']}".replace(" ", "_").replace("/", "-")  # noqa: E731
    todo = [{**r, "commit": commit} for r in runs if not (cache / f"{key(r)}.json").exists()]
    from hydrowalk.process_pool import process_pool

    with process_pool(max(1, args.workers)) as pool:
        for result in pool.map(run_one, todo):
            (cache / f"{key(result)}.json").write_text(json.dumps(result, indent=1, default=str))
            print(
                f"{result['name']} seed {result['seed']}: {result['metrics']['status']} error {result['metrics']['sagittal_speed_error']}",
                flush=True,
            )
    results = [json.loads((cache / f"{key(r)}.json").read_text()) for r in runs]
    # A trial (--tag) goes to bench/results/trials/; a tag may hold a dot, so no with_suffix.
    out = ROOT / "bench" / "results" / ("trials" if args.tag else "") / f"acceptance_{args.suite}{suffix}"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.parent.joinpath(out.name + ".json").write_text(json.dumps(results, indent=1, default=str) + "\n")
    md = table(results)
    if args.suite == "speeds":
        md += "\n\n" + speeds_summary(results)
    out.parent.joinpath(out.name + ".md").write_text(md + "\n")
    print(md)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
