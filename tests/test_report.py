"""``hydrowalk report`` on a synthetic full sweep: the claims table and the per-sweep tables
say what the cell metrics say."""

import dataclasses
import json

import pytest

from hydrowalk.bench.envelope import make_cells
from hydrowalk.bench.report import write_report


def _metrics(cell) -> dict:
    labels = dict(cell.labels)
    speed, height = labels.get("speed", 0.6), labels.get("height", 0.0)
    # Walks from 0.3 to 0.8 m/s at every height, to 1.0 m/s in 0.25 m or less; seed 2 of
    # the 0.9 m/s dry cell falls; coronal holds |c| <= 0.1 except for a 0.2 error at 0.3.
    fell = not (0.3 <= speed <= (1.0 if height <= 0.25 else 0.8)) or (speed == 0.9 and height == 0.0 and cell.seed == 2)
    coronal = labels.get("coronal", 0.0)
    push_fell = cell.sweep == "push" and labels["push_speed"] >= 7.0
    status = "fell" if fell or push_fell else "ok"
    return {
        "status": status,
        "fall_time": 3.0 if status == "fell" else None,
        "target_sagittal_speed": speed,
        "target_coronal_speed": coronal,
        "sagittal_speed_error": 0.01,
        "coronal_speed_error": 0.2 if abs(coronal) >= 0.3 else 0.01,
        "recovery_steps": 0,
        "max_speed_deviation_after_push": 0.4 if cell.sweep == "push" else None,
        "steps_to_recover": 2 if cell.sweep == "push" and status == "ok" else None,
    }


def test_report_of_a_synthetic_full_sweep(tmp_path):
    cells = make_cells("paper", "coros2010", (0, 1, 2), 30.0)
    results = [{"cell": dataclasses.asdict(c), "metrics": _metrics(c), "series": {}} for c in cells]
    results_dir = tmp_path / "results"
    results_dir.mkdir()
    envelope = {"diagram": "paper", "cells": len(cells), "duration": 30.0, "seeds": [0, 1, 2], "wall_time": 60.0, "quick": False, "rows": [], "results": results}
    (results_dir / "envelope.json").write_text(json.dumps(envelope))
    text = write_report(results_dir, tmp_path / "docs").read_text()
    assert "| Sagittal speed range, any water height | 0.2–0.8 m/s | 0.3 to 0.8 m/s |" in text
    # 0.9 m/s fails dry (one seed fell), so below the knee the range stops at 0.8 and has a gap at 0.9.
    assert "| Sagittal speed range in 0.25 m of water | 0.2–0.8 m/s | 0.3 to 1 m/s |" in text
    assert "| Sagittal speed range in 0 m of water | 0.2–0.8 m/s | 0.3 to 1 m/s (with gaps) |" in text
    assert "| Coronal speed range, any water height (at 0.6 m/s) | −0.1 to 0.1 m/s | -0.2 to 0.2 m/s |" in text
    assert "0 m, no fall at (m/s): back 4/5.4/6, front 4/5.4/6, left 4/5.4/6, right 4/5.4/6" in text
    assert "| 0 | ✗ 2/3, 0.01 |" not in text  # the grid row starts with the 0.1 m/s column
    dry_row = next(line for line in text.splitlines() if line.startswith("| 0 | ✗ 0/3, 0.01 | ✗ 0/3, 0.01 | ✓ 3/3"))
    assert "✗ 2/3, 0.01" in dry_row
    assert (tmp_path / "docs" / "results" / "coronal_fall_rate.png").stat().st_size > 0


def test_report_quotes_the_largest_random_sweep_and_judges_its_runs_again(tmp_path):
    from hydrowalk.bench.envelope import make_random_cells

    results = tmp_path / "results"
    results.mkdir()
    (results / "envelope.json").write_text(json.dumps({"diagram": "paper", "cells": 0, "duration": 30.0, "seeds": [0], "wall_time": 1.0, "rows": []}))

    def sweep(n: int, singular_index: int, fingerprint: str = "f") -> dict:
        runs = []
        for i, cell in enumerate(make_random_cells("paper", n, 0)):
            ok = {"status": "ok", "target_sagittal_speed": 0.5, "sagittal_speed_error": 0.01, "target_coronal_speed": 0.0, "coronal_speed_error": 0.01}
            bad = {"status": "diverged", "fall_time": 7.5, "reason": "ball joint l_hip reached pitch 1.43 rad, near its singularity"}
            # A stale "passed" flag in the file must not count: the rule is applied again.
            runs.append({"cell": dataclasses.asdict(cell), "metrics": bad if i == singular_index else ok, "passed": True})
        return {"diagram": "paper", "rng_seed": 0, "duration": 60.0, "wall_time": 120.0, "commit": "abc", "code_fingerprint": fingerprint, "results": runs}

    (results / "envelope_random_3_s0.json").write_text(json.dumps(sweep(3, 0)))
    (results / "envelope_random_4_s0.json").write_text(json.dumps(sweep(4, 2)))
    text = write_report(results, tmp_path / "docs").read_text()
    assert "3 of 4 runs passed (75.0 %" in text
    assert "| diverged: l_hip at its singular pitch | 1 | 2: 7.5" in text

    # A whole sweep of the code as it is wins over a larger one of other code; a selection of
    # runs (``_runs_``) of the code as it is does not.
    from hydrowalk.bench.envelope import code_fingerprint

    (results / "envelope_random_3_s1.json").write_text(json.dumps(sweep(3, 1, code_fingerprint())))
    (results / "envelope_random_4_s0_runs_0_1.json").write_text(json.dumps(sweep(4, 3, code_fingerprint())))
    text = write_report(results, tmp_path / "docs").read_text()
    assert "2 of 3 runs passed (66.7 %" in text and "| 1: 7.5" in text


def test_without_a_sweep_of_the_code_as_it_is_the_report_quotes_the_newest_commits(tmp_path):
    from hydrowalk.bench.envelope import make_random_cells, source_commit

    head = source_commit()
    if head is None:
        pytest.skip("needs the git checkout the package runs from")
    results = tmp_path / "results"
    results.mkdir()
    (results / "envelope.json").write_text(json.dumps({"diagram": "paper", "cells": 0, "duration": 30.0, "seeds": [0], "wall_time": 1.0, "rows": []}))

    def sweep(n: int, rng_seed: int, commit: str) -> dict:
        ok = {"status": "ok", "target_sagittal_speed": 0.5, "sagittal_speed_error": 0.01, "target_coronal_speed": 0.0, "coronal_speed_error": 0.01}
        runs = [{"cell": dataclasses.asdict(c), "metrics": ok} for c in make_random_cells("paper", n, rng_seed)]
        return {"diagram": "paper", "rng_seed": rng_seed, "duration": 60.0, "wall_time": 1.0, "commit": commit, "code_fingerprint": "other", "results": runs}

    # Both of other code: the larger sweep's commit is unknown to git, the smaller one's is HEAD.
    (results / "envelope_random_5_s1.json").write_text(json.dumps(sweep(5, 1, "0000000")))
    (results / "envelope_random_3_s9.json").write_text(json.dumps(sweep(3, 9, head)))
    text = write_report(results, tmp_path / "docs").read_text()
    assert "3 of 3 runs passed" in text and "rng seed 9" in text


def test_the_random_map_puts_each_run_at_its_drawn_condition_and_judges_it_again(tmp_path):
    from hydrowalk.bench.envelope import make_random_cells, sample_condition
    from hydrowalk.bench.report import random_map

    ok = {"status": "ok", "target_sagittal_speed": 0.5, "sagittal_speed_error": 0.01, "target_coronal_speed": 0.0, "coronal_speed_error": 0.01}
    fell = {"status": "fell", "fall_time": 9.0, "reason": "pelvis low"}
    cells = make_random_cells("paper", 6, 3)
    # Run 4 passes in the file's stale flag but its second-half error is above 0.05 m/s.
    metrics = [ok, fell, ok, ok, {**ok, "sagittal_speed_error": 0.08}, fell]
    results = [{"cell": dataclasses.asdict(c), "metrics": m, "passed": True} for c, m in zip(cells, metrics, strict=True)]
    path = tmp_path / "map.png"
    points = random_map(results, path)
    assert path.stat().st_size > 0
    assert [p["passed"] for p in points] == [True, False, True, True, False, False]
    for i, p in enumerate(points):
        drawn = sample_condition(3, i)
        assert p["index"] == i
        assert p["height"] == pytest.approx(drawn["height"]) and p["speed"] == pytest.approx(drawn["sagittal"])
        assert p["drag_factor"] == pytest.approx(drawn["density"] / 1000.0 * drawn["viscosity"])
        assert 1.0 <= p["drag_factor"] <= 3.0 + 1e-9


def test_a_newer_partial_sweep_replaces_the_full_sweeps_cells_of_its_sweeps(tmp_path):
    from hydrowalk.bench.envelope import code_fingerprint

    cells = make_cells("paper", "coros2010", (0, 1, 2), 30.0)
    results_dir = tmp_path / "results"
    results_dir.mkdir()
    full = [{"cell": dataclasses.asdict(c), "metrics": _metrics(c), "series": {}} for c in cells]
    envelope = {"diagram": "paper", "cells": len(cells), "duration": 30.0, "seeds": [0, 1, 2], "wall_time": 60.0, "quick": False, "rows": [],
                "results": full, "code_fingerprint": "older", "commit": None}
    (results_dir / "envelope.json").write_text(json.dumps(envelope))
    # The partial sweep (of the code as it is) walks every sagittal cell at 0.2-0.5 m/s and falls above.
    sagittal = [c for c in cells if c.sweep == "sagittal"]
    partial_runs = []
    for c in sagittal:
        m = _metrics(c)
        m["status"] = "ok" if 0.2 <= dict(c.labels)["speed"] <= 0.5 else "fell"
        partial_runs.append({"cell": dataclasses.asdict(c), "metrics": m, "series": {}})
    partial = {"diagram": "paper", "cells": len(sagittal), "duration": 30.0, "seeds": [0, 1, 2], "wall_time": 30.0, "results": partial_runs,
               "code_fingerprint": code_fingerprint(), "commit": None}
    (results_dir / "envelope_partial.json").write_text(json.dumps(partial))
    text = write_report(results_dir, tmp_path / "docs").read_text()
    assert "| Sagittal speed range, any water height | 0.2–0.8 m/s | 0.2 to 0.5 m/s |" in text
    assert f"The sagittal sweep comes from a newer sweep of it alone (`envelope_partial.json`: diagram `paper`, {len(sagittal)} runs of 30 s" in text
    # The coronal claim still reads the full sweep's cells.
    assert "| Coronal speed range, any water height (at 0.6 m/s) | −0.1 to 0.1 m/s | -0.2 to 0.2 m/s |" in text
    # Of other code than the full sweep's and at no later commit, the partial sweep is left out.
    partial["code_fingerprint"] = "other"
    (results_dir / "envelope_partial.json").write_text(json.dumps(partial))
    assert "| Sagittal speed range, any water height | 0.2–0.8 m/s | 0.3 to 0.8 m/s |" in write_report(results_dir, tmp_path / "docs").read_text()
