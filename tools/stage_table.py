"""Markdown table of the committed optimization stages, read from ``controllers/logs/*/``.

    .venv/bin/python tools/stage_table.py walk_v0.7_h0.50 walk_v0.3_h0.50 ...

One row per stage: generations, evaluations, wall time, eq. (2) best and what it is made of,
the start it continued from (``start_candidates.jsonl``, written by tools/shallow_stages.sh)
and the score of the hand-tuned gait it replaces (``hand_tuned_score.json``).
"""

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _score(path: Path) -> str:
    if not path.is_file():
        return "-"
    d = json.loads(path.read_text())
    details = d.get("details", {})
    status = details.get("status", "")
    if status in ("fell", "diverged"):
        return f"{status} at {details.get('fall_time', 0):.1f} s ({d['fitness']:.2e})"
    return f"{d['fitness']:.2e}"


def row(name: str) -> str:
    logs = ROOT / "controllers" / "logs" / name
    result = logs / "result.json"
    if not result.is_file():
        return f"| `{name}` | (running or not started) | | | | | | | |"
    r = json.loads(result.read_text())
    info = r.get("best_info", {})
    starts = []
    cands = logs / "start_candidates.jsonl"
    if cands.is_file():
        for line in cands.read_text().splitlines():
            c = json.loads(line)
            starts.append(f"{c['candidate']} {c['fitness']:.2e}")
    return (
        f"| `{name}` | {r['generations']} | {r['evaluations']} | {r['wall_time'] / 60:.0f} | {r['best_f']:.2e} | "
        f"{info.get('speed_error', float('nan')):.4f} | {info.get('max_swing_foot_height', float('nan')):.2f} | "
        f"{info.get('energy', 0):.0f} / {info.get('drag', 0):.0f} / {info.get('acc', 0):.1e} | "
        f"{'; '.join(starts) or '-'} | {_score(logs / 'hand_tuned_score.json')} |"
    )


def main(names: list[str]) -> int:
    if not names:
        raise SystemExit("stage_table.py: give stage names, e.g. walk_v0.7_h0.50 (folders under controllers/logs)")
    print(
        "| stage | generations | evaluations | wall [min] | eq. (2) best | speed error | swing lift [m] "
        "| f_energ / f_drag / f_acc | start candidates (eq. 2 at this height) | hand-tuned gait it replaces |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---|---|---|")
    for name in names:
        print(row(name))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
