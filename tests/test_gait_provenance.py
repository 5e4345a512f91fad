"""Each shipped gait's provenance record says which diagram it was optimized in and how that differs from paper.yaml."""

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
    old = {"name": "x", "duration": 20.0, "start": {"pose": "walking"}, "blocks": {"pd": Tagged("PdTracking", {}), "c": Tagged("SingleReference", {})}}
    paper = {"name": "paper", "duration": 60.0, "start": {"pose": "walking", "approach_speed": 0.6}, "blocks": {"pd": Tagged("PdTracking", {"k": 2.0}), "c": Tagged("ReferenceCombiner", {})}}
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
    assert "blocks.combiner: !SingleReference {} (paper.yaml: !ReferenceCombiner {drag_height_exponent: 1.0})" in record["optimized_in"]["differs_from_paper_yaml"]
