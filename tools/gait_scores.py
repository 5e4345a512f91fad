"""Score every shipped gait on eq. (2) in diagrams/paper.yaml: bench/results/gait_scores.json.

    python tools/gait_scores.py

Each ``controllers/walk_v*_h*.yaml`` is scored by ``hydrowalk optimize paper ... --score`` with the
checks of ``bench/results/reoptimize/continue_v<SPEED>.yaml`` (the 0.3 m/s gaits blended with the
shipped 0.7 m/s gait of their height), one gait after the other on one worker. Each score records
the SHA-256 of the gait file it scored; a score whose file is unchanged is kept, so a rerun scores
only the gaits that changed (and those whose partner changed), and the results file never holds a
score of another file than the one shipped.
"""

import argparse
import hashlib
import json

from reoptimize_summary import RESULTS, ROOT, default_commit, gaits, score_output

from hydrowalk.outputs import write_atomic

OUT = RESULTS / "gait_scores.json"
COMMAND = (
    "hydrowalk optimize paper --start controllers/NAME.yaml --speed V --water-height H "
    "--config bench/results/reoptimize/continue_vV.yaml [--set 'blend: {partner: walk_v0.7_hH}' for V = 0.3] "
    "--workers 1 --score, once per controllers/walk_v*_h*.yaml with its V and H (tools/gait_scores.py); "
    "fitness is eq. (2) with the config's checks"
)


def file_hash(name: str) -> str:
    return hashlib.sha256((ROOT / "controllers" / f"{name}.yaml").read_bytes()).hexdigest()


def read_files(name: str) -> dict[str, str]:
    """The gait files a score of ``name`` reads, with their hashes: the gait and, for a 0.3 m/s gait, its 0.7 m/s partner."""
    names = [name] + ([name.replace("walk_v0.3", "walk_v0.7")] if name.startswith("walk_v0.3") else [])
    return {f"controllers/{n}.yaml": file_hash(n) for n in names}


def _write(scores: list[dict]) -> None:
    write_atomic(OUT, json.dumps({"command": COMMAND, "scores": scores}, indent=1) + "\n")


def main() -> int:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()
    old = json.loads(OUT.read_text()).get("scores", []) if OUT.exists() else []
    kept = {s["reference"]: s for s in old if "files" in s}
    scores, commit = [], default_commit()
    for name, _speed, _height in gaits():
        reference = f"controllers/{name}.yaml"
        files = read_files(name)
        if reference in kept and kept[reference]["files"] == files:
            scores.append(kept[reference])
            continue
        print(f"score {name}", flush=True)
        scores.append({**json.loads(score_output(name)), "files": files, "commit": commit})
        done_refs = {s["reference"] for s in scores}
        _write(scores + [s for s in old if s["reference"] not in done_refs])  # the rest unchanged until scored
    _write(scores)
    print(OUT)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
