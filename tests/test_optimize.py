"""CMA-ES machinery: executors agree, checkpoints resume bit for bit."""

import dataclasses
import pickle
from pathlib import Path

import numpy as np
import pytest

from hydrowalk.optimize.cmaes import CHECKPOINT, optimize
from hydrowalk.optimize.executors import SerialExecutor, make_executor
from hydrowalk.optimize.problems import ProblemSpec, evaluate
from hydrowalk.optimize.settings import CmaSettings

ROSEN = ProblemSpec("rosenbrock")
SETTINGS = CmaSettings(sigma0=0.3, max_generations=3, seed=5)


def test_resume_after_an_interruption_is_bit_identical(tmp_path):
    x0 = np.array([0.5, -0.2, 0.1, 0.3])
    full = optimize(ROSEN, x0, SETTINGS, tmp_path / "full", SerialExecutor(), progress=False)

    # Run one generation, then "kill" (stop) and resume from the checkpoint in a fresh strategy.
    one = CmaSettings(sigma0=0.3, max_generations=3, seed=5)
    part = tmp_path / "part"
    calls = {"n": 0}

    class Killed(Exception):
        pass

    class DyingExecutor(SerialExecutor):
        def map(self, fn, *iterables, **kwargs):
            calls["n"] += 1
            if calls["n"] == 3:  # die in the middle of generation 2 (call 1 scores the start)
                raise Killed
            return super().map(fn, *iterables, **kwargs)

    with pytest.raises(Killed):
        optimize(ROSEN, x0, one, part, DyingExecutor(), progress=False)
    assert pickle.loads((part / CHECKPOINT).read_bytes())["generation"] == 1
    np.random.seed(12345)  # whatever the process did meanwhile must not matter
    resumed = optimize(ROSEN, x0, one, part, SerialExecutor(), resume=True, progress=False)
    assert resumed.generations == full.generations == 3
    assert resumed.best_f == full.best_f
    assert np.array_equal(resumed.best_x, full.best_x)
    assert [h["best"] for h in resumed.history] == [h["best"] for h in full.history]
    assert (part / "log.csv").read_text().count("\n") == 4
    assert (part / "convergence.png").stat().st_size > 1000


def test_the_start_is_scored_once_and_never_beaten_by_a_worse_best(tmp_path):
    """score_start: the start counts as a candidate, so starting at the optimum keeps the optimum;
    without it the best is the best sample, worse than that start."""
    ones = np.ones(3)  # the sphere's minimum, fitness 0
    settings = CmaSettings(sigma0=0.3, max_generations=2, seed=4, popsize=6)
    kept = optimize(ProblemSpec("sphere"), ones, settings, tmp_path / "a", SerialExecutor(), progress=False)
    assert kept.start_f == 0.0 and kept.best_f == 0.0 and np.array_equal(kept.best_x, ones)
    assert kept.evaluations == 1 + 2 * 6
    plain = optimize(ProblemSpec("sphere"), ones, dataclasses.replace(settings, score_start=False), tmp_path / "b", SerialExecutor(), progress=False)
    assert plain.start_f is None and plain.best_f > 0.0 and plain.evaluations == 2 * 6
    # The start's evaluation does not disturb CMA-ES's samples: both runs drew the same generations.
    assert [h["best"] for h in kept.history] == [h["best"] for h in plain.history]


def test_cma_es_converges_on_a_sphere(tmp_path):
    out = optimize(ProblemSpec("sphere"), np.zeros(4), CmaSettings(sigma0=0.5, max_generations=60, seed=2), tmp_path, SerialExecutor(), progress=False)
    assert out.best_f < 1e-4  # from 4.0 at the start
    assert np.allclose(out.best_x, 1.0, atol=0.01)


def test_process_pool_and_dask_give_the_same_results_as_serial():
    spec = ProblemSpec("standing_energy", (("duration", "0.1"),))
    xs = [np.array([v]) for v in (-0.3, 0.0, 0.4)]
    serial = [evaluate(spec, x)[0] for x in xs]
    with make_executor("process", workers=2) as pool:
        pooled = [r[0] for r in pool.map(evaluate, [spec] * 3, xs)]
    assert pooled == serial
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        executor = make_executor(dask_address=cluster.scheduler_address)
        dasked = [r[0] for r in executor.map(evaluate, [spec] * 3, xs)]
        executor._hydrowalk_client.close()
    assert dasked == serial


def test_a_worker_reuses_its_diagram_without_leaking_state():
    spec = ProblemSpec("standing_energy", (("duration", "0.1"),))
    a = evaluate(spec, np.array([0.2]))[0]
    evaluate(spec, np.array([-0.5]))
    assert evaluate(spec, np.array([0.2]))[0] == a


KILL_SCRIPT = """
import sys
import numpy as np
from hydrowalk.optimize.cmaes import optimize
from hydrowalk.optimize.settings import CmaSettings
from hydrowalk.optimize.executors import SerialExecutor
from hydrowalk.optimize.problems import ProblemSpec
optimize(ProblemSpec("sphere", (("sleep", "0.02"),)), np.zeros(3), CmaSettings(sigma0=0.4, max_generations=6, seed=9),
         sys.argv[1], SerialExecutor(), resume=len(sys.argv) > 2, progress=False)
"""


def test_sigkill_mid_generation_then_resume_matches_an_uninterrupted_run(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time

    settings = CmaSettings(sigma0=0.4, max_generations=6, seed=9)
    reference = optimize(ProblemSpec("sphere"), np.zeros(3), settings, tmp_path / "ref", SerialExecutor(), progress=False)
    out = tmp_path / "killed"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1])}
    proc = subprocess.Popen([sys.executable, "-c", KILL_SCRIPT, str(out)], env=env)
    deadline = time.time() + 60
    while time.time() < deadline:
        ckpt = out / CHECKPOINT
        if ckpt.exists() and pickle.loads(ckpt.read_bytes())["generation"] >= 2:
            break
        time.sleep(0.01)
    time.sleep(0.05)  # now inside a later generation's evaluations
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert pickle.loads((out / CHECKPOINT).read_bytes())["generation"] < 6, "the kill came too late to test anything"
    subprocess.run([sys.executable, "-c", KILL_SCRIPT, str(out), "resume"], env=env, check=True)
    state = pickle.loads((out / CHECKPOINT).read_bytes())
    assert state["generation"] == reference.generations
    assert state["best_f"] == reference.best_f
    assert np.array_equal(state["best_x"], reference.best_x)


def test_optimize_command_writes_reference_logs_and_plot(tmp_path):
    from hydrowalk.cli import main
    from hydrowalk.control.reference import load_reference

    out = tmp_path / "walk_test.yaml"
    code = main([
        "optimize", "coros2010", "--speed", "0.6", "--water-height", "0.0", "--out", str(out), "--serial",
        "--set", "cma: {max_generations: 2, popsize: 2, seed: 3}", "--set", "settle_steps: 1",
        "--set", "max_settle_time: 0.6", "--set", "evaluation_time: 0.3",
    ])
    assert code == 0
    ref = load_reference(out)
    assert ref.name == "walk_test"
    work = tmp_path / "logs" / "walk_test"
    assert (work / "log.csv").read_text().count("\n") == 3
    assert (work / "convergence.png").exists() and (work / CHECKPOINT).exists()


def test_a_staged_run_stops_at_its_budget_and_resumes_to_the_same_end(tmp_path):
    """stop_after ends an invocation at a generation count; resuming without it finishes the same run."""
    import dataclasses

    x0 = np.array([0.5, -0.2, 0.1, 0.3])
    full = optimize(ROSEN, x0, SETTINGS, tmp_path / "full", SerialExecutor(), progress=False)
    staged = tmp_path / "staged"
    first = optimize(ROSEN, x0, dataclasses.replace(SETTINGS, stop_after=2), staged, SerialExecutor(), progress=False)
    assert first.generations == 2 and (staged / "convergence.png").exists()
    second = optimize(ROSEN, x0, SETTINGS, staged, SerialExecutor(), resume=True, progress=False)
    assert second.generations == full.generations == 3
    assert second.best_f == full.best_f and np.array_equal(second.best_x, full.best_x)


def test_blend_check_adds_the_blended_walks_scores_and_blends_candidate_with_partner(monkeypatch):
    """The candidate's own eq. (2) score plus one per blend speed, each from a run whose combiner
    holds exactly the candidate (at its speed) and the partner (at the partner's speed)."""
    import dataclasses

    import hydrowalk.runner as runner
    from hydrowalk.control.reference import load_reference
    from hydrowalk.control.reference_set import load_variant, merge_variant
    from hydrowalk.optimize.gait_params import FreeKnots, parameter_vector, reference_to_yaml
    from hydrowalk.optimize.gait_problem import BlendCheck, OptimizationConfig, make_spec
    from hydrowalk.scenario import resolve_resource
    from hydrowalk.yaml_io import dump_yaml

    root = Path(__file__).resolve().parents[1] / "controllers"
    start = merge_variant(load_reference(root / "bip_walk_simbicon.yaml"), load_variant(root / "walk_v0.3_h0.50.yaml"), "start")
    short = dict(settle_steps=1, max_settle_time=0.4, evaluation_time=0.2)
    partner = (root / "walk_v0.7_h0.50.yaml").read_text()
    seen = []
    real_run = runner.run_scenario

    def recording_run(scenario, environment, **kw):
        result = real_run(scenario, environment, **kw)
        combiner = result.built.blocks["combiner"]
        seen.append((scenario.target.sagittal_speed, list(combiner.grid.speeds), combiner.weights_for(scenario.target.sagittal_speed, 0.5)))
        return result

    monkeypatch.setattr(runner, "run_scenario", recording_run)

    def run(config):
        spec = make_spec(
            str(resolve_resource("paper_optimize", "diagrams")), ["target: {sagittal_speed: 0.3}"], "water_0.5",
            ["liquid: {height: 0.5, profile: []}"], reference_to_yaml(start), dump_yaml(dataclasses.asdict(config)), partner,
        )
        return evaluate(spec, parameter_vector(start, FreeKnots()))

    alone, _ = run(OptimizationConfig(**short))
    total, details = run(OptimizationConfig(**short, blend=BlendCheck(partner="x", speeds=[0.45, 0.6])))
    assert [b["speed"] for b in details["blend"]] == [0.45, 0.6]
    assert total == pytest.approx(alone + sum(b["fitness"] for b in details["blend"]), rel=1e-12)
    assert seen[0][1] == [0.0] and seen[1][1] == [0.0]  # the candidate alone (!SingleReference)
    for (speed, grid, weights), expected in zip(seen[2:], (0.45, 0.6), strict=True):
        assert speed == expected and grid == [0.3, 0.7]
        r = ((expected - 0.3) / 0.4) ** 2
        np.testing.assert_allclose(weights, [1 - r, r], atol=1e-12)


@pytest.fixture
def recorded_runs(monkeypatch):
    """Every (scenario, result) that the gait problem runs, in order."""
    import hydrowalk.runner as runner

    runs = []
    real_run = runner.run_scenario

    def recording_run(scenario, environment, **kw):
        result = real_run(scenario, environment, **kw)
        runs.append((scenario, result))
        return result

    monkeypatch.setattr(runner, "run_scenario", recording_run)
    return runs


def score_walk_v07_at_half_metre(**config_fields) -> tuple[float, dict]:
    """The grid's 0.7 m/s gait at 0.5 m, scored by the gait problem with these config fields."""
    from hydrowalk.control.reference import load_reference
    from hydrowalk.control.reference_set import load_variant, merge_variant
    from hydrowalk.optimize.gait_params import FreeKnots, parameter_vector, reference_to_yaml
    from hydrowalk.optimize.gait_problem import OptimizationConfig, make_spec
    from hydrowalk.scenario import resolve_resource
    from hydrowalk.yaml_io import dump_yaml

    root = Path(__file__).resolve().parents[1] / "controllers"
    start = merge_variant(load_reference(root / "bip_walk_simbicon.yaml"), load_variant(root / "walk_v0.7_h0.50.yaml"), "start")
    config = OptimizationConfig(**config_fields)
    spec = make_spec(
        str(resolve_resource("paper_optimize", "diagrams")), ["target: {sagittal_speed: 0.7}"], "water_0.5",
        ["liquid: {height: 0.5, profile: []}"], reference_to_yaml(start), dump_yaml(dataclasses.asdict(config)),
    )
    return evaluate(spec, parameter_vector(start, FreeKnots()))


def test_stopping_after_the_window_scores_exactly_what_the_full_run_scores(recorded_runs):
    """post_window_time ends each run once its window is logged: the run is a prefix of the full
    one (same chunks), so eq. (2) over the window comes out bit for bit."""
    window = dict(settle_steps=1, max_settle_time=1.5, evaluation_time=0.3)
    full, full_details = score_walk_v07_at_half_metre(**window)
    early, early_details = score_walk_v07_at_half_metre(**window, post_window_time=0.05)
    sim_times = [result.metrics["sim_time"] for _, result in recorded_runs]
    assert full_details["status"] == "ok" and full_details["window_start"] < 1.0, "the settling strike must come before the cap"
    assert sim_times[0] == pytest.approx(1.8)
    window_end = full_details["window_start"] + 0.3
    assert window_end + 0.05 <= sim_times[1] < window_end + 0.05 + 0.25 + 1e-9  # the first 0.25 s chunk past it
    # All but the whole run's swing lift, a detail of the run as simulated, not of the window.
    early_details.pop("max_swing_foot_height"), full_details.pop("max_swing_foot_height")
    assert early == full and early_details == full_details


def test_ipm_offset_weight_scales_only_the_offset_part_of_the_motion_cost():
    """eq. (2)'s motion cost is sum m (1 + w R): linear in w, the paper's 0.1 by default. A run that
    learned no offset would make this test pass trivially, so the offset part must be non-zero."""
    short = dict(settle_steps=1, max_settle_time=1.5, evaluation_time=0.3, post_window_time=0.0)
    costs = {w: score_walk_v07_at_half_metre(**short, ipm_offset_weight=w)[1]["motion_cost"] for w in (0.0, 1.0, 3.0)}
    default = score_walk_v07_at_half_metre(**short)[1]["motion_cost"]
    offset_part = costs[1.0] - costs[0.0]
    assert offset_part > 1e-6 * costs[0.0]
    assert costs[3.0] == pytest.approx(costs[0.0] + 3.0 * offset_part, rel=1e-9)
    assert default == pytest.approx(costs[0.0] + 0.1 * offset_part, rel=1e-9)


def test_optimization_config_values_no_run_can_use_are_one_line():
    from hydrowalk.errors import ConfigError
    from hydrowalk.optimize.gait_problem import OptimizationConfig, check_config

    check_config(OptimizationConfig(post_window_time=0.0), "cfg.yaml")
    for bad, key in (
        (dict(post_window_time=-1.0), "post_window_time"),
        (dict(post_window_time=float("nan")), "post_window_time"),
        (dict(evaluation_time=0.0), "evaluation_time"),
        (dict(max_settle_time=float("inf")), "max_settle_time"),
        (dict(settle_steps=-2), "settle_steps"),
        (dict(ipm_offset_weight=-0.1), "ipm_offset_weight"),
        (dict(ipm_offset_weight=float("nan")), "ipm_offset_weight"),
    ):
        with pytest.raises(ConfigError, match=rf"^cfg\.yaml: {key}: .*; allowed: "):
            check_config(OptimizationConfig(**bad), "cfg.yaml")


def test_extra_speeds_add_the_candidates_own_walks_at_those_targets(recorded_runs):
    """extra_speeds: the candidate alone (the same reference file, !SingleReference) at each
    extra target, each scored on eq. (2) at that target and added to its own score."""
    short = dict(settle_steps=1, max_settle_time=0.4, evaluation_time=0.2)
    alone, alone_details = score_walk_v07_at_half_metre(**short)
    total, details = score_walk_v07_at_half_metre(**short, extra_speeds=[0.8, 0.5])
    assert [e["speed"] for e in details["extra"]] == [0.8, 0.5]
    assert total == pytest.approx(alone + sum(e["fitness"] for e in details["extra"]), rel=1e-12)
    assert details["motion_cost"] == alone_details["motion_cost"]
    seen = [(sc.target.sagittal_speed, sc.controllers[0], list(r.built.blocks["combiner"].grid.speeds)) for sc, r in recorded_runs]
    assert [v for v, _, _ in seen] == [0.7, 0.7, 0.8, 0.5]
    assert seen[2][1] == seen[3][1] == seen[1][1]  # the candidate's file
    assert all(grid == [0.0] for _, _, grid in seen)  # alone (!SingleReference), never blended


def test_the_optimize_package_imports_without_a_cycle():
    """Every import between hydrowalk.optimize modules, at module level or inside functions, forms a DAG."""
    import ast
    import graphlib

    package = Path(__file__).resolve().parents[1] / "hydrowalk" / "optimize"
    graph: dict[str, set[str]] = {}
    for path in package.glob("*.py"):
        name = f"hydrowalk.optimize.{path.stem}"
        edges = graph.setdefault(name, set())
        for node in ast.walk(ast.parse(path.read_text())):
            targets = [node.module or ""] if isinstance(node, ast.ImportFrom) else [a.name for a in getattr(node, "names", [])] if isinstance(node, ast.Import) else []
            edges.update(t for t in targets if t.startswith("hydrowalk.optimize.") and t != name)
    assert len(graph) >= 7
    list(graphlib.TopologicalSorter(graph).static_order())  # raises CycleError on a cycle


def test_workers_register_a_problem_kind_from_the_module_the_spec_names():
    from hydrowalk.optimize.gait_problem import make_spec

    spec = make_spec("diagrams/paper.yaml", [], "water_0.5", [], "", "")
    assert spec.kind == "gait" and spec.module == "hydrowalk.optimize.gait_problem"
    with pytest.raises(KeyError, match="'no_such_kind' is not registered"):
        evaluate(ProblemSpec("no_such_kind"), np.zeros(1))


def test_optimize_paper_runs_the_shipped_diagram_with_only_the_optimizers_settings():
    """``hydrowalk optimize paper`` optimizes paper.yaml itself: the optimization settings replace the
    combiner by the candidate alone and drop the walk-in; every other key and block is paper.yaml's."""
    from hydrowalk.optimize.gait_problem import OptimizationConfig
    from hydrowalk.optimize.run import prepare
    from hydrowalk.scenario import config_values, load_scenario

    paper = config_values(load_scenario("paper", ["target: {sagittal_speed: 0.7}"]))
    run = prepare("paper", 0.7, 0.75, OptimizationConfig(), start="walk_v0.7_h0.50")
    optimized = config_values(run.scenario)
    from hydrowalk.registry import REGISTRY

    assert type(run.scenario.blocks["combiner"]).__name__ == "SingleReference"
    assert optimized["blocks"].pop("combiner") == config_values(REGISTRY.get("SingleReference").config_type())
    assert type(load_scenario("paper").blocks["combiner"]).__name__ == "ReferenceCombiner"
    paper["blocks"].pop("combiner")
    assert paper["start"]["approach_speed"] == 0.6 and optimized["start"]["approach_speed"] is None
    paper["start"]["approach_speed"] = None
    assert optimized == paper
    # The workers rebuild the same scenario from the spec.
    assert config_values(load_scenario(run.spec.get("diagram"), run.spec.get("overlays").split("\n---\n"))) == config_values(run.scenario)
    # With both settings off the optimizer runs paper.yaml unchanged.
    plain = prepare("paper", 0.7, 0.75, OptimizationConfig(single_reference=False, walk_in=True), start="walk_v0.7_h0.50")
    assert config_values(plain.scenario) == config_values(load_scenario("paper", ["target: {sagittal_speed: 0.7}"]))
