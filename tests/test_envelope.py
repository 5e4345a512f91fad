"""Envelope machinery: cells pass by the envelope's thresholds, the cache resumes without recomputing."""

import json

import pytest

from hydrowalk.bench import envelope
from hydrowalk.bench.envelope import Cell, cell_passes, make_cells, run_envelope, summarize


def test_pass_threshold_is_absolute_below_1_ms_and_relative_above():
    assert cell_passes({"status": "ok", "target_sagittal_speed": 0.6, "sagittal_speed_error": 0.05})
    assert not cell_passes({"status": "ok", "target_sagittal_speed": 0.6, "sagittal_speed_error": 0.051})
    assert cell_passes({"status": "ok", "target_sagittal_speed": 1.2, "sagittal_speed_error": 0.059})
    assert not cell_passes({"status": "fell", "target_sagittal_speed": 0.6, "sagittal_speed_error": 0.0})


def test_coronal_cells_must_also_hold_the_sideways_target():
    walked = {"status": "ok", "target_sagittal_speed": 0.6, "sagittal_speed_error": 0.01, "target_coronal_speed": 0.3, "coronal_speed_error": 0.08}
    assert cell_passes(walked, "sagittal")
    assert not cell_passes(walked, "coronal")
    assert cell_passes({**walked, "coronal_speed_error": 0.05}, "coronal")
    assert not cell_passes({**walked, "coronal_speed_error": None}, "coronal")


def test_full_sweep_has_every_condition_of_the_issue():
    cells = make_cells("paper", "coros2010", (0, 1, 2), 30.0)
    by = {}
    for c in cells:
        by.setdefault(c.sweep, set()).add(c.labels)
    assert len(by["sagittal"]) == 12 * 5
    assert len(by["coronal"]) == 7 * 3
    assert len(by["liquid"]) == 3 * 3 * 2
    assert len(by["push"]) == 5 * 4 * 2
    assert len(by["ramp"]) == 2
    assert len({c.key() for c in cells}) == len(cells)


def test_cache_resumes_without_recomputing(tmp_path, monkeypatch):
    cells = [Cell("sagittal", "standing", "dry", seed, 0.2, ("target: {sagittal_speed: 0.0}",), (), (("speed", 0.0),)) for seed in (0, 1)]
    first = run_envelope(cells, tmp_path, workers=2, progress=False)
    assert all(r["metrics"]["status"] == "ok" for r in first)
    # A second sweep over finished cells starts no worker at all.
    def fake_pool(*args, **kwargs):
        raise AssertionError("no pool should start for cached cells")

    monkeypatch.setattr(envelope.concurrent.futures, "ProcessPoolExecutor", fake_pool)
    again = run_envelope(cells, tmp_path, progress=False)
    assert [r["key"] for r in again] == [r["key"] for r in first]
    assert json.dumps(again, sort_keys=True) == json.dumps(first, sort_keys=True)
    rows = summarize(again)["rows"]
    assert len(rows) == 1 and rows[0]["runs"] == 2 and rows[0]["fall_rate"] == 0.0


def test_a_changed_controller_file_changes_the_cache_folder(tmp_path):
    """Cells cached by other code or other gaits are not reused: the cache folder is the fingerprint."""
    gait = tmp_path / "walk.yaml"
    code = tmp_path / "block.py"
    gait.write_text("step_time: 0.7\n")
    code.write_text("x = 1\n")
    before = envelope.code_fingerprint([code, gait])
    assert envelope.code_fingerprint([code, gait]) == before
    gait.write_text("step_time: 0.6\n")
    assert envelope.code_fingerprint([code, gait]) != before
    names = {p.name for p in envelope.fingerprint_sources()}
    assert {"envelope.py", "paper.yaml", "bip_walk_simbicon.yaml", "water_0.5.yaml"} <= names


def test_envelope_quick_and_report_run_end_to_end(tmp_path):
    from hydrowalk.cli import main

    results = tmp_path / "results"
    argv = ["envelope", "--diagram", "standing", "--baseline", "", "--quick", "--seeds", "0", "--duration", "0.3",
            "--max-cells", "2", "--workers", "2", "--cache", str(tmp_path / "cache"), "--out", str(results / "envelope.json")]
    assert main(argv) == 0
    data = json.loads((results / "envelope.json").read_text())
    assert data["cells"] == 2 and len(data["results"]) == 2
    # Standing still is not walking at 0.3 m/s: those cells must be reported as failures.
    assert not any(r["passed"] for r in data["results"])
    assert main(["report", "--results", str(results), "--docs", str(tmp_path / "docs")]) == 0
    report = (tmp_path / "docs" / "RESULTS.md").read_text()
    assert "| claim | paper | hydrowalk (measured) |" in report and "none passed" in report
    assert (tmp_path / "docs" / "results" / "fall_rate.png").exists()


def test_speed_cells_reach_their_target_before_the_measured_half():
    from hydrowalk.scenario import load_scenario
    from hydrowalk.targets import target_at

    cells = [c for c in make_cells("paper", None, (0,), 30.0) if c.sweep in ("sagittal", "coronal")]
    for cell in cells[:: max(1, len(cells) // 12)] + cells[-1:]:
        labels = dict(cell.labels)
        scenario = load_scenario(cell.diagram, list(cell.overlays))
        want = (labels.get("speed", 0.6), labels.get("coronal", 0.0))
        start = target_at(scenario.target, 0.0)
        assert start[:2] == pytest.approx((0.6, 0.0))
        for t in (0.5 * cell.duration, cell.duration):
            assert target_at(scenario.target, t)[:2] == pytest.approx(want)


def test_a_smoke_run_never_replaces_the_full_sweep_results(tmp_path, monkeypatch):
    from hydrowalk.cli import main

    monkeypatch.chdir(tmp_path)
    full = tmp_path / "bench" / "results" / "envelope.json"
    full.parent.mkdir(parents=True)
    full.write_text("{}")
    argv = ["envelope", "--diagram", "standing", "--baseline", "", "--quick", "--seeds", "0", "--duration", "0.1", "--max-cells", "1", "--workers", "1"]
    assert main(argv) == 0
    assert full.read_text() == "{}"
    assert json.loads((full.parent / "envelope_partial.json").read_text())["cells"] == 1


def test_sweep_names_are_the_sweeps_the_envelope_builds_and_select_a_subset(tmp_path, monkeypatch):
    from hydrowalk.cli import main

    cells = make_cells("standing", "standing", (0,), 0.1)
    assert tuple(dict.fromkeys(c.sweep for c in cells)) == envelope.SWEEP_NAMES
    monkeypatch.chdir(tmp_path)
    argv = ["envelope", "--diagram", "standing", "--baseline", "", "--seeds", "0", "--duration", "0.05", "--sweeps", "ramp", "--workers", "1"]
    assert main(argv) == 0
    summary = json.loads((tmp_path / "bench" / "results" / "envelope_partial.json").read_text())
    assert summary["sweeps"] == ["ramp"] and summary["cells"] == 1 and [r["cell"]["sweep"] for r in summary["results"]] == ["ramp"]
    assert not (tmp_path / "bench" / "results" / "envelope.json").exists()


def test_liquid_cells_start_in_water_and_switch_to_their_liquid():
    from hydrowalk.environment import load_environment
    from hydrowalk.scenario import resolve_resource

    cells = [c for c in make_cells("paper", None, (0,), 30.0) if c.sweep == "liquid"]
    assert len(cells) == 18
    for cell in cells:
        labels = dict(cell.labels)
        liquid = load_environment(resolve_resource(cell.environment, "environments"), list(cell.environment_overlays)).liquid
        assert (liquid.height, liquid.density, liquid.viscosity) == (labels["height"], 1000.0, 1.0)
        [change] = liquid.schedule
        assert change.time == envelope.LIQUID_SWITCH_TIME < 0.5 * cell.duration
        assert (change.density, change.viscosity) == (1000.0 * labels["density"], labels["viscosity"])


def test_a_report_states_the_ramp_start_its_results_were_run_with():
    from hydrowalk.bench.envelope import APPROACH_TIME, approach, approach_time_of

    def result(sweep: str, overlays: list[str]) -> dict:
        return {"cell": {"sweep": sweep, "overlays": overlays}}

    older = [result("ramp", ["target: {sagittal_speed: 0.6}"]), result("sagittal", ["target: {sagittal_speed: 0.6, schedule: [{time: 0.5, sagittal_speed: 0.1}]}"])]
    assert approach_time_of(older) == 0.5
    assert approach_time_of([result("sagittal", [approach(0.3)])]) == APPROACH_TIME
    assert approach_time_of([result("ramp", ["target: {sagittal_speed: 0.6}"])]) is None
