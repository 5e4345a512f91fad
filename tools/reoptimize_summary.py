"""Summarize tools/reoptimize.py: each shipped gait's eq. (2) score in diagrams/paper.yaml and the best of one generation of continuation there.

Reads ``bench/results/reoptimize/scores/<gait>.json`` (``hydrowalk optimize paper ... --score``) and
``controllers/logs/reoptimize/<gait>/result.json`` and ``log.json`` (the continuation, its start
scored as a candidate), and writes ``bench/results/reoptimize/summary.json``: per gait the score of
the gait shipped at ``commit``, the best candidate's score and speed error, and whether the best is
that gait itself. The scores of the gaits shipped now are ``tools/gait_scores.py``'s.

A score is the optimizer's objective with the config's checks: eq. (2) at the gait's own speed
(``alone``) plus eq. (2) of each extra speed and blend. The continuation's first candidate is the
shipped gait with the same settings as ``--score``, so the two scores must agree bit for bit; the
tool stops if they do not. A gait whose continuation has no result.json is listed with
``continuation: null``.

Usage: ``python tools/reoptimize_summary.py [--commit COMMIT]`` (default: the last commit that
changed the code, diagrams, environments or gaits the runs read).
"""

import argparse
import json
import shlex
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results"
REOPT = RESULTS / "reoptimize"
WORK = ROOT / "controllers" / "logs" / "reoptimize"
SPEEDS = ("0.7", "0.3")
HEIGHTS = ("1.00", "0.75", "0.50", "0.25", "0.00")
CMA = "cma: {seed: 1, sigma0: 0.02, stop_after: 1}"
"""The continuation's CMA-ES settings (tools/reoptimize.py)."""
INPUTS = ("hydrowalk", "diagrams", "environments", "controllers", ":(exclude)controllers/provenance")
"""What the runs read: a commit that changes none of these runs them identically."""


def gaits() -> list[tuple[str, float, float]]:
    """(name, speed, height) in the order tools/reoptimize.py runs them."""
    return [(f"walk_v{v}_h{h}", float(v), float(h)) for v in SPEEDS for h in HEIGHTS]


def arguments(name: str) -> str:
    """The optimize arguments the score and the continuation share, as tools/reoptimize.py runs them."""
    v, h = name.split("_")[1][1:], name.split("_")[2][1:]
    partner = f" --set 'blend: {{partner: walk_v0.7_h{h}}}'" if v == "0.3" else ""
    return (
        f"hydrowalk optimize paper --start controllers/{name}.yaml --speed {v} --water-height {h} "
        f"--config bench/results/reoptimize/continue_v{v}.yaml{partner}"
    )


def hydrowalk_argv(command: str) -> list[str]:
    """A ``hydrowalk ...`` command line as an argument list for this interpreter."""
    words = shlex.split(command)
    if words[0] != "hydrowalk":
        raise ValueError(f"not a hydrowalk command: {command}")
    return [sys.executable, "-m", "hydrowalk.cli", *words[1:]]


def score_output(name: str) -> str:
    """The JSON ``hydrowalk optimize ... --score`` prints for gait ``name`` (``arguments``); stops on a failed run."""
    done = subprocess.run(hydrowalk_argv(arguments(name) + " --workers 1 --score"), cwd=ROOT, capture_output=True, text=True)
    if done.returncode:
        sys.stderr.write(done.stderr)
        raise SystemExit(f"{name}: --score exited with {done.returncode}")
    return done.stdout


def continue_command(name: str) -> str:
    return (
        arguments(name)
        + f" --out bench/results/reoptimize/{name}.yaml --work-dir controllers/logs/reoptimize/{name} --workers 1 --set '{CMA}'"
    )


def checks(fitness: float, details: dict) -> dict:
    """The score split into eq. (2) alone at the gait's speed and each extra speed's and blend's."""
    parts = [{"check": kind, "speed": d["speed"], "fitness": d["fitness"], "status": d["status"], "speed_error": d.get("speed_error")}
             for kind in ("extra", "blend") for d in details.get(kind, [])]  # fmt: skip
    return {
        "fitness": fitness,
        "alone": fitness - sum(p["fitness"] for p in parts),
        "status": details.get("status"),
        "speed_error": details.get("speed_error"),
        "checks": parts,
    }


def continuation(name: str, shipped: float) -> dict | None:
    result_file = WORK / name / "result.json"
    if not result_file.is_file():
        return None
    result = json.loads(result_file.read_text())
    history = json.loads((WORK / name / "log.json").read_text())
    if result["start_f"] != shipped:
        raise SystemExit(f"{name}: the continuation scored its start {result['start_f']!r}, --score {shipped!r}; the runs differ")
    best_is_shipped = result["best_f"] == result["start_f"]
    return {
        "command": continue_command(name),
        "generations": result["generations"],
        "evaluations": result["evaluations"],
        "popsize": history[-1]["popsize"],
        "wall_time_s": round(result["wall_time"]),
        "sigma": history[-1]["sigma"],
        "generation_median": history[-1]["median"],
        "best": checks(result["best_f"], result["best_info"]),
        "best_is_shipped": best_is_shipped,
        "candidate_file": None if best_is_shipped else f"bench/results/reoptimize/{name}.yaml",
    }


def markdown(summary: dict) -> str:
    """The table of docs/OPTIMIZATION.md: per gait the checks, the shipped gait's score and the continuation's best."""
    from gait_provenance import holds_candidate, short
    lines = [
        "| gait | checks beside eq. (2) | score in `paper.yaml` | eq. (2) alone | speed error [m/s] | best of one generation | its speed error [m/s] | verdict |",
        "|---|---|---:|---:|---:|---:|---:|---|",
    ]
    for row in summary["gaits"]:
        shipped, run = row["shipped"], row["continuation"]
        checked = ", ".join(f"{'alone' if c['check'] == 'extra' else 'blend'} at {c['speed']}" for c in shipped["checks"]) or "—"
        if not run:
            best = "not run | | not continued"
        else:
            verdict = "no candidate beats it" if run["best_is_shipped"] else "shipped" if holds_candidate(row) else "a candidate beats it"
            best = f"{short(run['best']['fitness'])} | {run['best']['speed_error']:.4f} | {verdict}"
        lines.append(
            f"| `{Path(row['gait']).stem}` | {checked} | {short(shipped['fitness'])} | {short(shipped['alone'])} | {shipped['speed_error']:.4f} | {best} |"
        )
    return "\n".join(lines)


def default_commit() -> str:
    return subprocess.run(
        ["git", "log", "-1", "--format=%h", "--", *INPUTS], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.strip()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--commit", default="", help="the commit the runs ran on (default: the last commit changing what they read)")
    parser.add_argument("--markdown", action="store_true", help="also print docs/OPTIMIZATION.md's table")
    args = parser.parse_args()
    commit = args.commit or default_commit()
    rows = []
    for name, speed, height in gaits():
        score = json.loads((REOPT / "scores" / f"{name}.json").read_text())
        rows.append(
            {
                "gait": f"controllers/{name}.yaml",
                "speed": speed,
                "water_height": height,
                "score_command": arguments(name) + " --workers 1 --score",
                "shipped": checks(score["fitness"], score["details"]),
                "continuation": continuation(name, score["fitness"]),
            }
        )
    summary = {
        "about": (
            "Each gait shipped at commit scored on eq. (2) in diagrams/paper.yaml (shipped.fitness: eq. (2) at its speed, 'alone', plus its "
            "checks) and continued there for one CMA-ES generation from itself, the shipped gait scored as a candidate "
            "(continuation.best, best_is_shipped). Written by tools/reoptimize_summary.py from tools/reoptimize.py's results."
        ),
        "commit": commit,
        "configs": {v: f"bench/results/reoptimize/continue_v{v}.yaml" for v in SPEEDS},
        "cma": CMA,
        "gaits": rows,
    }
    (REOPT / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    print(REOPT / "summary.json")
    if args.markdown:
        print(markdown(summary))


if __name__ == "__main__":
    main()
