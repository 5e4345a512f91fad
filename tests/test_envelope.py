"""Envelope machinery: cells pass by the envelope's thresholds, the cache resumes without recomputing."""

import dataclasses
import json

import numpy as np
import pytest

from hydrowalk.bench import envelope
from hydrowalk.bench.envelope import Cell, cell_passes, make_cells, make_random_cells, run_envelope, summarize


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


# The randomized envelope: the sampler's domain, its determinism and the summary statistics.

RANDOM_DRAWS = 400


def _conditions(rng_seed: int = 0, count: int = RANDOM_DRAWS) -> list[dict]:
    return [envelope.sample_condition(rng_seed, i) for i in range(count)]


def test_random_conditions_stay_inside_the_paper_domain():
    for c in _conditions():
        assert envelope.in_domain(c["height"], c["sagittal"], c["coronal"], c["density"], c["viscosity"]), c
        event = c["event"]
        assert event["kind"] in envelope.EVENT_KINDS
        if event["kind"] == "none":
            assert set(event) == {"kind"}
            continue
        assert envelope.EVENT_EARLIEST <= event["time"] <= envelope.RANDOM_DURATION - envelope.EVENT_MARGIN
        if event["kind"] == "speed":
            assert envelope.in_domain(c["height"], event["sagittal_speed"], event["coronal_speed"], c["density"], c["viscosity"])
        elif event["kind"] == "liquid":
            assert envelope.in_domain(c["height"], c["sagittal"], c["coronal"], event["density"], event["viscosity"])
        elif event["kind"] == "height":
            assert abs(event["height"] - c["height"]) <= envelope.MAX_HEIGHT_CHANGE + 1e-9
            # The speeds in force stay allowed at the new depth (fast or wide walks stay below the knee).
            assert envelope.in_domain(event["height"], c["sagittal"], c["coronal"], c["density"], c["viscosity"])
        else:
            assert envelope.BALL_SPEED_RANGE[0] <= event["speed"] <= envelope.BALL_SPEED_RANGE[1]
            assert event["direction"] in envelope.PUSH_DIRECTIONS


def test_random_draws_cover_the_domain_and_only_the_allowed_corners():
    cs = _conditions()
    heights = np.array([c["height"] for c in cs])
    sagittal = np.array([c["sagittal"] for c in cs])
    coronal = np.array([c["coronal"] for c in cs])
    drag = np.array([c["density"] / 1000.0 * c["viscosity"] for c in cs])
    # Uniform depth: about a quarter of the draws in each quarter of [0, 1] m (400 draws: sd about 0.02).
    counts, _ = np.histogram(heights, bins=4, range=(0.0, 1.0))
    assert np.all(np.abs(counts / len(cs) - 0.25) < 0.08)
    shallow = heights <= envelope.SHALLOW_HEIGHT
    assert sagittal[shallow].max() > 0.9 and sagittal[~shallow].max() <= 0.8
    assert np.abs(coronal[shallow]).max() > 0.15 and np.abs(coronal[~shallow]).max() <= 0.1
    assert drag.max() <= envelope.MAX_DRAG_FACTOR and drag.max() > 2.8
    kinds = [c["event"]["kind"] for c in cs]
    assert all(40 < kinds.count(k) < 120 for k in envelope.EVENT_KINDS)


def test_density_viscosity_draws_are_uniform_under_the_drag_bound():
    """The allowed region is {1000 <= rho <= 1500, 1 <= mu <= 3, rho mu <= 3000}: its area splits
    at mu = 2 into a full rectangle (500 x 1) and the part under the hyperbola, so the share of
    draws with mu < 2 is 500 / (500 + integral_2^3 (3000/mu - 1000) dmu)."""
    upper = 3000.0 * np.log(1.5) - 1000.0
    expected = 500.0 / (500.0 + upper)
    mu = np.array([c["viscosity"] for c in _conditions(rng_seed=7, count=2000)])
    assert abs(np.mean(mu < 2.0) - expected) < 0.035


def test_random_stream_is_fixed_by_the_rng_seed_and_extends_with_n():
    assert _conditions(3, 50) == _conditions(3, 50)
    assert _conditions(3, 50) != _conditions(4, 50)
    small = envelope.make_random_cells("paper", 10, 5)
    large = envelope.make_random_cells("paper", 30, 5)
    assert [c.key() for c in large[:10]] == [c.key() for c in small]
    assert len({c.key() for c in large}) == 30


def test_random_cell_sets_the_targets_liquid_and_event_from_the_start():
    from hydrowalk.environment import load_environment
    from hydrowalk.scenario import load_scenario, resolve_resource
    from hydrowalk.targets import target_at

    conditions = {c["event"]["kind"]: c for c in _conditions(count=60)}
    diagram_rate = load_scenario("paper").target.max_speed_rate
    assert diagram_rate > 0.0
    for kind, c in conditions.items():
        cell = envelope.random_cell(c, "paper")
        scenario = load_scenario(cell.diagram, [*cell.overlays, f"duration: {cell.duration}", f"seed: {cell.seed}"])
        env = load_environment(resolve_resource(cell.environment, "environments"), list(cell.environment_overlays))
        # The diagram's own start and target rate are kept: no approach ramp of the sweep's own,
        # the condition's targets from t = 0, a speed change approached at the diagram's rate.
        assert scenario.start.pose == "walking" and scenario.target.max_speed_rate == diagram_rate
        assert np.allclose(target_at(scenario.target, 0.0)[:2], [c["sagittal"], c["coronal"]])
        assert env.liquid.height == c["height"] and env.liquid.density == c["density"] and env.liquid.viscosity == c["viscosity"]
        event = c["event"]
        if kind == "speed":
            new_speeds = np.array([event["sagittal_speed"], event["coronal_speed"]])
            reach = np.abs(new_speeds - [c["sagittal"], c["coronal"]]).max() / diagram_rate
            assert np.allclose(target_at(scenario.target, event["time"] + reach + 1e-6)[:2], new_speeds)
            assert not np.allclose(target_at(scenario.target, event["time"] + 0.5 * reach)[:2], new_speeds)
        if kind in ("liquid", "height"):
            (change,) = env.liquid.schedule
            assert change.time == event["time"]
            assert (change.height, change.density) == ((event["height"], None) if kind == "height" else (None, event["density"]))
        if kind == "ball":
            (push,) = env.pushes
            assert (push.time, push.mass, push.speed, push.direction) == (event["time"], 5.0, event["speed"], event["direction"])
        if kind == "none":
            assert not env.pushes and not env.liquid.schedule and not scenario.target.schedule


def test_wilson_interval_bounds_solve_the_score_equation():
    """Each Wilson bound p solves (k/n - p)^2 = z^2 p (1 - p) / n; at k = 0 the upper bound is z^2 / (n + z^2)."""
    z = envelope.WILSON_Z
    for k, n in ((0, 10), (3, 10), (291, 300), (300, 300), (1, 1)):
        low, high = envelope.wilson_interval(k, n)
        assert 0.0 <= low <= k / n <= high <= 1.0
        for p in (low, high):
            assert (k / n - p) ** 2 == pytest.approx(z * z * p * (1 - p) / n, abs=1e-12)
    assert envelope.wilson_interval(0, 10)[1] == pytest.approx(z * z / (10 + z * z))
    assert envelope.wilson_interval(300, 300)[0] == pytest.approx(300 / (300 + z * z))
    assert envelope.wilson_interval(0, 0) == (0.0, 1.0)


def _random_result(index: int, metrics: dict, kind: str = "none", event_time: float | None = None) -> dict:
    labels = [("index", index), ("height", 0.5), ("sagittal", 0.6), ("event_kind", kind)]
    if event_time is not None:
        labels.append(("event_time", event_time))
    return {"cell": {"sweep": "random", "labels": labels}, "metrics": metrics}


def causes_of(summary: dict) -> dict:
    return {f["cause"]: f for f in summary["failures"]}


def test_random_summary_counts_passes_and_groups_failures_by_cause():
    walk = {"status": "ok", "target_sagittal_speed": 0.6, "sagittal_speed_error": 0.01, "target_coronal_speed": 0.1, "coronal_speed_error": 0.02}
    singular = {"status": "diverged", "fall_time": 5.1, "reason": "ball joint r_hip reached pitch 1.43 rad, near its singularity"}
    results = [
        _random_result(0, walk),
        _random_result(1, {**walk, "coronal_speed_error": 0.06}),
        _random_result(2, {"status": "fell", "fall_time": 2.3, "reason": "pelvis at 0.41 m, below 0.55 m"}),
        _random_result(3, singular, "speed", 20.0),
        _random_result(4, {**singular, "fall_time": 31.0}, "liquid", 20.0),
        _random_result(5, {**walk, "sagittal_speed_error": 0.3, "pushes": [{"steps_to_recover": 4, "time_to_recover": None}]}, "ball", 15.0),
        _random_result(6, {**walk, "pushes": [{"steps_to_recover": None, "time_to_recover": None}]}, "ball", 15.0),
        _random_result(7, {"status": "fell", "fall_time": 12.0, "reason": "l_knee touched the ground"}),
        _random_result(8, {"status": "launched", "fall_time": 18.6, "reason": "both feet above 0.5 m (the lower at 0.50 m): the body left the ground"}),
        _random_result(9, {"status": "launched", "fall_time": 20.5, "reason": "both feet above 0.5 m (the lower at 0.51 m): the body left the ground"}),
        _random_result(10, {"status": "launched", "fall_time": 3.0, "reason": "pelvis at 3.02 m, above 3.0 m: the body left the ground"}),
    ]
    s = envelope.summarize_random(results)
    # A ball run is judged on its recovery, not on the second-half error.
    assert s["runs"] == 11 and s["passed"] == 2 and s["pass_rate"] == 2 / 11
    assert s["pass_rate_95"] == list(envelope.wilson_interval(2, 11))
    # Launches group by the test that ended them, whatever height each reason quotes.
    assert [r["index"] for r in causes_of(s)["launched: both feet off the floor"]["runs"]] == [8, 9]
    assert [r["index"] for r in causes_of(s)["launched: pelvis high"]["runs"]] == [10]
    causes = {f["cause"]: f for f in s["failures"]}
    assert causes["diverged: r_hip at its singular pitch"]["count"] == 2
    assert [r["after_event"] for r in causes["diverged: r_hip at its singular pitch"]["runs"]] == [False, True]
    assert causes["fell: pelvis low"]["runs"][0]["time"] == 2.3
    assert causes["fell: l_knee touched the ground"]["count"] == 1
    assert causes["stood: coronal error above 0.05 m/s"]["runs"][0]["index"] == 1
    assert causes["stood: not back within 0.05 m/s after the ball"]["runs"][0]["index"] == 6
    assert s["failures"][0]["count"] == 2  # the largest group first
    assert s["by_event"]["ball"] == {"runs": 2, "passed": 1} and s["by_event"]["none"] == {"runs": 7, "passed": 1}
    assert sum(f["count"] for f in s["failures"]) == s["runs"] - s["passed"]


def test_random_envelope_runs_end_to_end_and_resumes(tmp_path):
    from hydrowalk.cli import main

    out = tmp_path / "random.json"
    argv = ["envelope", "--random", "2", "--rng-seed", "4", "--diagram", "standing", "--duration", "0.3",
            "--workers", "2", "--cache", str(tmp_path / "cache"), "--out", str(out)]
    assert main(argv) == 0
    data = json.loads(out.read_text())
    assert data["rng_seed"] == 4 and data["cells"] == 2 and len(data["results"]) == 2
    assert [dict(r["cell"]["labels"])["index"] for r in data["results"]] == [0, 1]
    # Standing still walks at no target speed: every run fails and its failure is counted once.
    assert data["random"]["passed"] == 0 and sum(f["count"] for f in data["random"]["failures"]) == 2
    cached = list((tmp_path / "cache").rglob("*.json"))
    assert len(cached) == 2
    stamps = [p.stat().st_mtime_ns for p in cached]
    assert main(argv) == 0
    assert [p.stat().st_mtime_ns for p in cached] == stamps
    assert json.loads(out.read_text())["results"] == data["results"]


def test_random_envelope_indices_run_those_runs_of_the_stream(tmp_path, capsys):
    """--indices picks runs of the stream: the same cells (draws, seeds, events) as those indices of
    the full stream, in the stream's order; an index beyond N, or --indices without --random, is bad
    input before any run."""
    from hydrowalk.cli import main

    cache = tmp_path / "cache"
    argv = ["envelope", "--random", "5", "--rng-seed", "3", "--diagram", "standing", "--duration", "0.1", "--workers", "1", "--cache", str(cache)]
    out = tmp_path / "picked.json"
    assert main([*argv, "--indices", "4", "1", "4", "--out", str(out)]) == 0
    data = json.loads(out.read_text())
    stream = make_random_cells("standing", 5, 3, 0.1)
    assert [r["cell"] for r in data["results"]] == [json.loads(json.dumps(dataclasses.asdict(stream[i]))) for i in (1, 4)]
    assert data["cells"] == 2 and data["random"]["runs"] == 2
    assert len(list(cache.rglob("*.json"))) == 2
    capsys.readouterr()
    assert main([*argv, "--indices", "5"]) == 2
    assert "--indices 5; allowed: 0 to 4" in capsys.readouterr().err
    assert main(["envelope", "--indices", "1"]) == 2
    assert "--indices needs --random" in capsys.readouterr().err
    assert len(list(cache.rglob("*.json"))) == 2


def test_dask_cluster_runs_the_same_cells_into_the_same_cache(tmp_path, monkeypatch):
    distributed = pytest.importorskip("distributed")
    cells = [Cell("sagittal", "standing", "dry", seed, 0.2, ("target: {sagittal_speed: 0.0}",), (), (("speed", 0.0),)) for seed in (0, 1)]
    local = run_envelope(cells, tmp_path / "local", workers=2, progress=False)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        remote = run_envelope(cells, tmp_path / "dask", progress=False, dask_address=cluster.scheduler_address)

    def timeless(results: list[dict]) -> list[dict]:
        drop = {"wall_time", "real_time_factor"}
        return [{"key": r["key"], "passed": r["passed"], "metrics": {k: v for k, v in r["metrics"].items() if k not in drop}} for r in results]

    assert remote[0]["metrics"]["status"] == "ok"
    assert timeless(remote) == timeless(local)
    # The client wrote the cache: a local sweep over the same folder starts no worker.
    def no_pool(*args, **kwargs):
        raise AssertionError("no pool should start for cached cells")

    monkeypatch.setattr(envelope.concurrent.futures, "ProcessPoolExecutor", no_pool)
    assert timeless(run_envelope(cells, tmp_path / "dask", progress=False)) == timeless(local)


def test_a_dask_address_without_a_scheme_is_bad_input(capsys):
    from hydrowalk.cli import main

    assert main(["envelope", "--random", "2", "--dask", "localhost:8786"]) == 2
    assert "--dask: 'localhost:8786' is not a scheduler address" in capsys.readouterr().err
