"""Write into each controllers/provenance/<gait>.json the diagram the gait was optimized in, how it differs from paper.yaml, and its re-optimization in paper.yaml.

The record's ``diagram``, as the file stood at the record's ``commit`` (``git show``), is compared
key by key and block setting by block setting with diagrams/paper.yaml as it is now (its base
chain merged). A key one file sets and the other leaves out is listed as "not set": the block's
or the scenario's default of the code at that time applies there. The optimizer sets the run's
duration, target speed and water height itself, so those keys say nothing about the gait.

``reoptimized_in_paper_yaml`` comes from bench/results/reoptimize/summary.json
(tools/reoptimize.py, tools/reoptimize_summary.py): the gait's eq. (2) score in paper.yaml, the
best candidate of one generation of continuation from it there, and a one-line verdict. Adopting a
better candidate is not this tool's business: it must pass the 60 s acceptance first.

Run after shipping or re-optimizing a gait (``python tools/gait_provenance.py``);
tests/test_gait_provenance.py checks that the committed records are this tool's output.
"""

import itertools
import json
import shlex
import subprocess
from pathlib import Path

from hydrowalk.scenario import NOT_INHERITED, read_diagram
from hydrowalk.yaml_io import Tagged, merge, parse_yaml

ROOT = Path(__file__).resolve().parents[1]
PROVENANCE = ROOT / "controllers" / "provenance"
REOPTIMIZATION = ROOT / "bench" / "results" / "reoptimize" / "summary.json"
REOPTIMIZED = "reoptimized_in_paper_yaml"
SET_BY_THE_OPTIMIZER = ("duration", "target", "environment")
"""Keys every optimizer run replaces (duration from the evaluation window, target speed, water height)."""


def _show(value: object) -> str:
    if isinstance(value, Tagged):
        fields = ", ".join(f"{k}: {_show(v)}" for k, v in (value.value or {}).items())
        return f"!{value.tag} {{{fields}}}"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_show(v)}" for k, v in value.items()) + "}"
    return json.dumps(value)


def differences(diagram: object, paper: object, path: str = "") -> list[str]:
    """'key: value (paper.yaml: value)' for every setting whose text differs."""
    if isinstance(diagram, Tagged) or isinstance(paper, Tagged):
        if not (isinstance(diagram, Tagged) and isinstance(paper, Tagged)) or diagram.tag != paper.tag:
            return [f"{path}: {_show(diagram)} (paper.yaml: {_show(paper)})"]
        return differences(diagram.value or {}, paper.value or {}, path)
    if isinstance(diagram, dict) and isinstance(paper, dict):
        out = []
        for key in [*diagram, *(k for k in paper if k not in diagram)]:
            if not path and key in (*NOT_INHERITED, *SET_BY_THE_OPTIMIZER):
                continue
            where = f"{path}.{key}" if path else str(key)
            if key not in diagram:
                out.append(f"{where}: not set (paper.yaml: {_show(paper[key])})")
            elif key not in paper:
                out.append(f"{where}: {_show(diagram[key])} (paper.yaml: not set)")
            else:
                out += differences(diagram[key], paper[key], where)
        return out
    return [] if diagram == paper else [f"{path}: {_show(diagram)} (paper.yaml: {_show(paper)})"]


def optimized_in(record: dict) -> dict:
    """The ``optimized_in`` entry of one provenance record."""
    text = subprocess.run(
        ["git", "show", f"{record['commit']}:{record['diagram']}"], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout
    diagram = parse_yaml(text, f"{record['diagram']} at {record['commit']}")
    if "base" in diagram:
        raise SystemExit(f"{record['gait']}: {record['diagram']} at {record['commit']} names a base; resolve it before comparing")
    paper = read_diagram(ROOT / "diagrams" / "paper.yaml")
    return {
        "diagram": record["diagram"],
        "as_of_commit": record["commit"],
        "differs_from_paper_yaml": differences(diagram, paper),
        "about": (
            "The diagram file the gait was optimized in, as it stood at the commit that shipped the gait, against "
            "diagrams/paper.yaml now; 'not set' means the default of the code of that time. Duration, target and "
            "environment are left out: the optimizer sets them for every run. 'hydrowalk optimize paper' "
            "optimizes paper.yaml itself, with the candidate in place of the combiner and no walk-in "
            "(optimization settings single_reference and walk_in)."
        ),
    }


def short(x: float) -> str:
    """Three significant digits, as the docs write scores: 1.17e6."""
    mantissa, exponent = f"{x:.2e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def verdict(shipped: float, best: float | None, best_is_shipped: bool | None) -> str:
    """The re-optimization's result in one line (None: no continuation was run)."""
    if best is None:
        return "scored in paper.yaml, not continued there"
    if best_is_shipped:
        return "no candidate of one generation of continuation in paper.yaml beats this gait on eq. (2)"
    return f"a candidate scores {short(best)} against this gait's {short(shipped)}; not shipped until it passes the 60 s acceptance"


def settings(config_file: str, command: str) -> dict:
    """The optimization settings a continuation ran with: the config file and the command's ``--set`` overlays."""
    data = parse_yaml((ROOT / config_file).read_text(), config_file) or {}
    words = shlex.split(command)
    for flag, overlay in itertools.pairwise(words):
        if flag == "--set":
            data = merge(data, parse_yaml(overlay, "--set") or {})
    return data


def reoptimized_in(record: dict, summary: dict) -> dict:
    """The ``reoptimized_in_paper_yaml`` entry of one provenance record, from the summary's row for its gait."""
    [row] = [r for r in summary["gaits"] if r["gait"] == record["gait"]]
    config = summary["configs"][str(row["speed"])]
    shipped, run = row["shipped"], row["continuation"] or {}
    best = run.get("best", {})
    return {
        "diagram": "diagrams/paper.yaml",
        "score_command": row["score_command"],
        "command": run.get("command"),
        "config": config,
        "settings": settings(config, run.get("command", row["score_command"])),
        "commit": summary["commit"],
        "generations": run.get("generations", 0),
        "evaluations": run.get("evaluations", 0),
        "shipped_score": shipped["fitness"],
        "shipped_eq2_alone": shipped["alone"],
        "shipped_speed_error": shipped["speed_error"],
        "best_score": best.get("fitness"),
        "best_eq2_alone": best.get("alone"),
        "best_speed_error": best.get("speed_error"),
        "best_is_shipped": run.get("best_is_shipped"),
        "verdict": verdict(shipped["fitness"], best.get("fitness"), run.get("best_is_shipped")),
        "results_file": str(REOPTIMIZATION.relative_to(ROOT)),
        "about": (
            "This gait scored on eq. (2) in diagrams/paper.yaml as it ships (score_command; score: eq. (2) at its speed plus the "
            "settings' extra speeds and blends; eq2_alone: at its speed only) and, when command is set, continued there for one "
            "CMA-ES generation from itself, the gait itself one of the candidates (best_*). 'diagram' above is where the gait was made."
        ),
    }


def updated(path: Path) -> str:
    record = json.loads(path.read_text())
    record["optimized_in"] = optimized_in(record)
    record[REOPTIMIZED] = reoptimized_in(record, json.loads(REOPTIMIZATION.read_text()))
    return json.dumps(record, indent=1) + "\n"


def main() -> None:
    for path in sorted(PROVENANCE.glob("*.json")):
        path.write_text(updated(path))
        print(path)


if __name__ == "__main__":
    main()
