"""Each shipped gait's provenance record says which diagram it was optimized in and how that differs from paper.yaml."""

import hashlib
import json
import subprocess

import pytest

from hydrowalk.yaml_io import Tagged
from tests.tools_loader import ROOT, load_tool

tool = load_tool("gait_provenance")
RECORDS = sorted((ROOT / "controllers" / "provenance").glob("*.json"))


def _have_commit(commit: str) -> bool:
    done = subprocess.run(["git", "cat-file", "-e", f"{commit}^{{commit}}"], cwd=ROOT, capture_output=True)
    return done.returncode == 0


def test_differences_name_every_setting_that_differs():
    old = {
        "name": "x",
        "duration": 20.0,
        "start": {"pose": "walking"},
        "blocks": {"pd": Tagged("PdTracking", {}), "c": Tagged("SingleReference", {})},
    }
    paper = {
        "name": "paper",
        "duration": 60.0,
        "start": {"pose": "walking", "approach_speed": 0.6},
        "blocks": {"pd": Tagged("PdTracking", {"k": 2.0}), "c": Tagged("ReferenceCombiner", {})},
    }
    assert tool.differences(old, paper) == [
        "start.approach_speed: not set (paper.yaml: 0.6)",
        "blocks.pd.k: not set (paper.yaml: 2.0)",
        "blocks.c: !SingleReference {} (paper.yaml: !ReferenceCombiner {})",
    ]
    assert tool.differences(paper, paper) == []


@pytest.mark.parametrize("path", RECORDS, ids=[p.stem for p in RECORDS])
def test_the_committed_record_is_the_tools_output(path):
    record = json.loads(path.read_text())
    if not _have_commit(record["commit"]):
        pytest.skip(f"git history without {record['commit']} (a shallow clone or an sdist)")
    assert path.read_text() == tool.updated(path), "run tools/gait_provenance.py"
    # Every gait names its diagram; one optimized in another diagram than paper.yaml says how that differs.
    assert record["optimized_in"]["diagram"] == record["diagram"]
    if record["diagram"] == "diagrams/paper.yaml":
        # A continuation in paper.yaml: the replaced gait's record is kept, and it was made elsewhere.
        assert record["continued_from"]["gait"] == record["gait"]
        assert record["continued_from"]["diagram"] != "diagrams/paper.yaml"
        assert record["eq2_score"] < record["replaced_gait_score"]
    else:
        assert (
            "blocks.combiner: !SingleReference {} (paper.yaml: !ReferenceCombiner {drag_height_exponent: 1.0})"
            in record["optimized_in"]["differs_from_paper_yaml"]
        )


def test_verdict_names_the_better_candidate_with_both_scores():
    assert tool.short(1169415.4378) == "1.17e6"
    assert tool.verdict(5.72e5, 5.72e5, True) == "no candidate of one generation of continuation in paper.yaml beats this gait on eq. (2)"
    assert tool.verdict(5.72e5, 4.9e5, False) == (
        "a candidate scores 4.90e5 against this gait's 5.72e5; not shipped until it passes the 60 s acceptance"
    )
    assert tool.verdict(5.72e5, None, None) == "scored in paper.yaml, not continued there"


def test_settings_are_the_config_file_with_the_commands_overlays():
    command = (
        "hydrowalk optimize paper --start controllers/walk_v0.3_h0.50.yaml --speed 0.3 --water-height 0.50 "
        "--config bench/results/reoptimize/continue_v0.3.yaml --set 'blend: {partner: walk_v0.7_h0.50}' "
        "--set 'cma: {seed: 1, sigma0: 0.02, stop_after: 1}'"
    )
    assert tool.settings("bench/results/reoptimize/continue_v0.3.yaml", command) == {
        "post_window_time": 0.5,
        "max_settle_time": 8.0,
        "blend": {"speeds": [0.45], "partner": "walk_v0.7_h0.50"},
        "cma": {"seed": 1, "sigma0": 0.02, "stop_after": 1},
    }


@pytest.mark.parametrize("path", RECORDS, ids=[p.stem for p in RECORDS])
def test_the_reoptimization_entry_agrees_with_the_scores_and_never_ranks_a_worse_candidate_first(path):
    record = json.loads(path.read_text())
    scores = json.loads((ROOT / "bench" / "results" / "gait_scores.json").read_text())["scores"]
    [score] = [s for s in scores if s["reference"] == record["gait"]]
    if tool.REOPTIMIZED not in record:
        # A shipped continuation: --score of the committed file reruns what the continuation scored
        # for its best candidate, so eq. (2) at its own speed agrees bit for bit; so does the whole
        # score unless a blend check's partner gait has changed since.
        checks = sum(d["fitness"] for kind in ("extra", "blend") for d in score["details"].get(kind, []))
        assert record["eq2_score_details"]["alone"] == pytest.approx(score["fitness"] - checks, rel=1e-12, abs=0.0)
        if "blend_partner" not in record:
            assert record["eq2_score"] == score["fitness"]
        return
    entry = record[tool.REOPTIMIZED]
    # --score and the continuation's first candidate are two runs of the same gait with the same settings.
    assert entry["shipped_score"] == score["fitness"]
    if entry["best_score"] is not None:
        # The shipped gait is one of the candidates, so the best is never worse than it.
        assert entry["best_score"] <= entry["shipped_score"]
        assert entry["best_is_shipped"] == (entry["best_score"] == entry["shipped_score"])


def test_every_score_is_of_the_gait_files_that_ship():
    scores = json.loads((ROOT / "bench" / "results" / "gait_scores.json").read_text())["scores"]
    gaits = sorted((ROOT / "controllers").glob("walk_v*_h*.yaml"))
    assert sorted(s["reference"] for s in scores) == [f"controllers/{g.name}" for g in gaits]
    for s in scores:
        for file, digest in s["files"].items():
            assert hashlib.sha256((ROOT / file).read_bytes()).hexdigest() == digest, (
                f"{s['reference']}: {file} changed; run tools/gait_scores.py"
            )
