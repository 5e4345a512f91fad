"""Write into each controllers/provenance/<gait>.json the diagram the gait was optimized in and how it differs from paper.yaml.

The record's ``diagram``, as the file stood at the record's ``commit`` (``git show``), is compared
key by key and block setting by block setting with diagrams/paper.yaml as it is now (its base
chain merged). A key one file sets and the other leaves out is listed as "not set": the block's
or the scenario's default of the code at that time applies there. The optimizer sets the run's
duration, target speed and water height itself, so those keys say nothing about the gait.

Run after shipping or re-optimizing a gait (``python tools/gait_provenance.py``);
tests/test_gait_provenance.py checks that the committed records are this tool's output.
"""

import json
import subprocess
from pathlib import Path

from hydrowalk.scenario import NOT_INHERITED, read_diagram
from hydrowalk.yaml_io import Tagged, parse_yaml

ROOT = Path(__file__).resolve().parents[1]
PROVENANCE = ROOT / "controllers" / "provenance"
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


def updated(path: Path) -> str:
    record = json.loads(path.read_text())
    record["optimized_in"] = optimized_in(record)
    return json.dumps(record, indent=1) + "\n"


def main() -> None:
    for path in sorted(PROVENANCE.glob("*.json")):
        path.write_text(updated(path))
        print(path)


if __name__ == "__main__":
    main()
