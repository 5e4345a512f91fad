"""Write into each controllers/provenance/<gait>.json the diagram the gait was optimized in, how it differs from paper.yaml, and its re-optimization in paper.yaml.

The record's ``diagram``, as the file stood at the record's ``commit`` (``git show``), is compared
key by key and block setting by block setting with diagrams/paper.yaml as it is now (its base
chain merged). A key one file sets and the other leaves out is listed as "not set": the block's
or the scenario's default of the code at that time applies there. The optimizer sets the run's
duration, target speed and water height itself, so those keys say nothing about the gait.

``reoptimized_in_paper_yaml`` comes from bench/results/reoptimize/summary.json
(tools/reoptimize.py, tools/reoptimize_summary.py): the gait's eq. (2) score in paper.yaml, the
best candidate of one generation of continuation from it there, and a one-line verdict. Adopting a
better candidate is not this tool's business: it must pass the 60 s acceptance first. Once a
candidate is shipped (its file copied over the gait, its header and ``source`` line kept apart),
the gait's record becomes that continuation's: made in diagrams/paper.yaml by the continuation's
command, from the gait it replaced, whose record (as of the summary's commit) is kept whole under
``continued_from``.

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
    """The ``optimized_in`` entry of one provenance record: its diagram as of the commit it ran on
    (``start_gait.commit`` for a continuation in paper.yaml, else the commit that shipped it)."""
    commit = record["start_gait"]["commit"] if record["diagram"] == "diagrams/paper.yaml" else record["commit"]
    text = subprocess.run(["git", "show", f"{commit}:{record['diagram']}"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    diagram = parse_yaml(text, f"{record['diagram']} at {commit}")
    if "base" in diagram:
        raise SystemExit(f"{record['gait']}: {record['diagram']} at {commit} names a base; resolve it before comparing")
    paper = read_diagram(ROOT / "diagrams" / "paper.yaml")
    return {
        "diagram": record["diagram"],
        "as_of_commit": commit,
        "differs_from_paper_yaml": differences(diagram, paper),
        "about": (
            "The diagram file the gait was optimized in, as it stood at the commit it ran on, against "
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


def settings_overlays(command: str, data: dict | None = None) -> dict:
    """``data`` (default empty) with the command's ``--set`` overlays merged in, in order."""
    data = data or {}
    for flag, overlay in itertools.pairwise(shlex.split(command)):
        if flag == "--set":
            data = merge(data, parse_yaml(overlay, "--set") or {})
    return data


def settings(config_file: str, command: str) -> dict:
    """The optimization settings a continuation ran with: the config file and the command's ``--set`` overlays."""
    return settings_overlays(command, parse_yaml((ROOT / config_file).read_text(), config_file) or {})


def summary_row(summary: dict, gait: str) -> dict:
    """The summary's row of ``gait`` (a path such as controllers/walk_v0.7_h0.50.yaml)."""
    [row] = [r for r in summary["gaits"] if r["gait"] == gait]
    return row


def reoptimized_in(record: dict, summary: dict) -> dict:
    """The ``reoptimized_in_paper_yaml`` entry of one provenance record, from the summary's row for its gait."""
    row = summary_row(summary, record["gait"])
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


def gait_settings(path: Path) -> dict:
    """A gait file's settings without its ``source`` line (where it came from, not what it is)."""
    data = parse_yaml(path.read_text(), str(path)) or {}
    data.pop("source", None)
    return data


def holds_candidate(row: dict) -> bool:
    """Whether the gait file of a summary row now holds its continuation's best candidate."""
    candidate = (row["continuation"] or {}).get("candidate_file")
    return bool(candidate) and gait_settings(ROOT / row["gait"]) == gait_settings(ROOT / candidate)


def shipping_commit(gait: str) -> str:
    """The last commit that changed the gait file."""
    return subprocess.run(
        ["git", "log", "-1", "--format=%h", "--", gait], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.strip()


def blend_partner(command: str, commit: str) -> dict:
    """For a continuation blended with a partner gait (``--set 'blend: {partner: NAME}'``), that gait as it stood then."""
    partner = settings_overlays(command).get("blend", {}).get("partner")
    return {"blend_partner": {"gait": f"controllers/{partner}.yaml", "commit": commit}} if partner else {}


def adopted_record(gait: str, summary: dict) -> dict:
    """The record of a gait that is its continuation's best candidate, the replaced gait's record under ``continued_from``."""
    row = summary_row(summary, gait)
    run = row["continuation"]
    previous = json.loads(
        subprocess.run(
            ["git", "show", f"{summary['commit']}:controllers/provenance/{Path(gait).stem}.json"],
            cwd=ROOT,
            capture_output=True,
            text=True,
            check=True,
        ).stdout
    )
    previous.pop(REOPTIMIZED, None)
    for key in ("optimized_in", "eq2_score_in_paper_optimize_shipped"):  # derived entries, kept in the replaced gait's summary row
        previous.pop(key, None)
    config = summary["configs"][str(row["speed"])]
    ran_with = settings(config, run["command"])
    return {
        "about": (
            "How this gait was made: one CMA-ES generation of continuation in diagrams/paper.yaml from the gait it replaced "
            "(start_gait, a file in git at that commit; its own record is continued_from), the replaced gait one of the candidates. "
            "optimizer_settings is the config file, settings what it and the command's overlays set; eq2_score is the best "
            "candidate's objective (eq. (2) plus the settings' extra speeds and blends); commit is the commit that shipped the gait."
        ),
        "gait": gait,
        "speed": row["speed"],
        "water_height": row["water_height"],
        "diagram": "diagrams/paper.yaml",
        "command": run["command"],
        "start_gait": {"commit": summary["commit"], "path": gait},
        "optimizer_settings": config,
        "settings": ran_with,
        "seed": ran_with["cma"]["seed"],
        "generations": run["generations"],
        "evaluations": run["evaluations"],
        "popsize": run["popsize"],
        "wall_time_s": run["wall_time_s"],
        "eq2_score": run["best"]["fitness"],
        "eq2_score_details": run["best"],
        "replaced_gait_score": row["shipped"]["fitness"],
        **blend_partner(run["command"], summary["commit"]),
        "results_file": str(REOPTIMIZATION.relative_to(ROOT)),
        "commit": shipping_commit(gait),
        "continued_from": previous,
    }


def updated(path: Path) -> str:
    record = json.loads(path.read_text())
    summary = json.loads(REOPTIMIZATION.read_text())
    if holds_candidate(summary_row(summary, record["gait"])):
        record = adopted_record(record["gait"], summary)
        record["optimized_in"] = optimized_in(record)
    else:
        record["optimized_in"] = optimized_in(record)
        record[REOPTIMIZED] = reoptimized_in(record, summary)
    return json.dumps(record, indent=1) + "\n"


def main() -> None:
    for path in sorted(PROVENANCE.glob("*.json")):
        path.write_text(updated(path))
        print(path)


if __name__ == "__main__":
    main()
