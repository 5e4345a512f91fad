"""End-to-end runs: standing holds, falls and blow-ups end with a status, runs repeat exactly."""

import numpy as np
import pytest

from hydrowalk.environment import Environment
from hydrowalk.runner import run_scenario
from hydrowalk.scenario import load_scenario

METRIC_KEYS = {
    "fell", "fall_time", "status", "sim_time", "wall_time", "real_time_factor", "foot_strikes", "recovery_steps",
    "target_sagittal_speed", "mean_sagittal_speed", "sagittal_speed_error", "target_coronal_speed", "mean_coronal_speed",
    "coronal_speed_error", "max_swing_foot_height", "energy", "water_height", "density", "viscosity", "environment",
    "diagram", "seed", "hydrowalk_version", "drake_version",
}
TIMING_KEYS = {"wall_time", "real_time_factor"}
DRY = Environment(name="dry")


def test_standing_holds_for_20_seconds_on_dry_ground():
    result = run_scenario(load_scenario("standing", ["duration: 20"]), DRY, progress=False)
    m = result.metrics
    assert METRIC_KEYS <= set(m)
    assert m["status"] == "ok" and m["fell"] is False and m["fall_time"] is None
    assert m["sim_time"] == pytest.approx(20.0)
    assert abs(m["mean_sagittal_speed"]) < 0.01
    # Standing still: the pelvis never drops more than 3 cm from its start height.
    pelvis_z = result.logs["pelvis"][:, 2]
    assert pelvis_z.min() > pelvis_z[0] - 0.03
    # Statics at the end (the sway has died out): the feet carry the weight, their friction forces
    # cancel (the legs may squeeze the floor between them), and their load-weighted centre of
    # pressure lies under the COM.
    load, cop, friction = result.logs["foot_load"][-1], result.logs["foot_cop"][-1], result.logs["foot_friction"][-1]
    assert load.sum() == pytest.approx(70.4 * 9.81, rel=0.01) and np.abs(friction.sum(axis=0)).max() < 1.0
    np.testing.assert_allclose(load @ cop / load.sum(), result.logs["com"][-1][:2], atol=0.001)


def test_same_seed_same_metrics_different_seed_different_start():
    s = load_scenario("standing", ["duration: 1.0", "seed: 7"])
    a = run_scenario(s, DRY, progress=False).metrics
    b = run_scenario(s, DRY, progress=False).metrics
    assert {k: v for k, v in a.items() if k not in TIMING_KEYS} == {k: v for k, v in b.items() if k not in TIMING_KEYS}
    c = run_scenario(load_scenario("standing", ["duration: 1.0", "seed: 8"]), DRY, progress=False).metrics
    assert c["energy"] != a["energy"]


@pytest.mark.parametrize("at_target_speed,expected", [(True, 0.45), (False, 0.9)])
def test_the_start_moves_at_the_target_speed_only_when_asked(at_target_speed, expected):
    flag = str(at_target_speed).lower()
    s = load_scenario("standing", ["duration: 0.01", "target: {sagittal_speed: 0.45}", f"start: {{at_target_speed: {flag}, sagittal_velocity: 0.9}}"])
    com_velocity = run_scenario(s, DRY, progress=False).logs["com_velocity"]
    # Logged before the first step: every body moves forward at the start speed, nothing else.
    np.testing.assert_allclose(com_velocity[0], [expected, 0.0, 0.0], atol=1e-9)


def test_a_limp_character_falls_and_the_run_stops_early():
    gains = "{" + ", ".join(f"{k}: [0, 0]" for k in ("pelvis_torso", "torso_head", "shoulder", "elbow", "hip", "knee", "ankle", "toe")) + "}"
    s = load_scenario("standing", ["duration: 10", f"blocks: {{controller: {{gains: {gains}}}}}"])
    result = run_scenario(s, DRY, progress=False)
    m = result.metrics
    assert m["status"] == "fell" and m["fell"] is True
    assert 0.0 < m["fall_time"] < 3.0
    assert m["sim_time"] == pytest.approx(m["fall_time"], abs=0.011)
    assert m["reason"]
    # The sample that ends the run is in every channel: the logs stay aligned with their time.
    assert {len(v) for v in result.logs.values()} == {len(result.logs["time"])}


def test_a_blow_up_ends_as_diverged_not_a_traceback(tmp_path, monkeypatch):
    from tests.fakes import register_fakes

    register_fakes(monkeypatch)
    path = tmp_path / "boom.yaml"
    path.write_text("duration: 2\nblocks: {boom: !ExplodingTorque {}}\n")
    m = run_scenario(load_scenario(path), DRY, progress=False).metrics
    assert m["status"] in ("diverged", "fell")
    assert m["sim_time"] < 1.0
    assert METRIC_KEYS <= set(m)


def test_standing_gains_are_capped_for_explicit_stability_at_a_coarser_step():
    # Uncapped, these gains stood at dt 5e-4 but fell after 2.3 s at dt 1e-3 (the unloaded
    # foot's roll and the thigh's twist have tiny inertia): the cap keeps dt 1e-3 standing.
    s = load_scenario("standing", ["duration: 5", "plant: {time_step: 1e-3}"])
    result = run_scenario(s, DRY, progress=False)
    assert result.metrics["status"] == "ok"
    pd = result.built.blocks["controller"]
    model, plant = result.built.model, result.built.plant
    from hydrowalk.model.poses import pose_positions

    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, pose_positions(plant, model, "standing"))
    inertia = 1.0 / np.diag(np.linalg.inv(plant.CalcMassMatrix(ctx)))
    assert np.all(pd.kd[6:] * 1e-3 / inertia[6:] <= 0.4 + 1e-12)
    assert np.all(pd.kp[6:] * 1e-6 / inertia[6:] <= 0.4 + 1e-12)


def test_a_bug_in_a_block_ends_the_run_with_status_error_and_keeps_the_logs(tmp_path, monkeypatch):
    from tests.fakes import register_fakes

    register_fakes(monkeypatch)
    path = tmp_path / "buggy.yaml"
    path.write_text("duration: 1\nblocks: {buggy: !BuggyBlock {start: 0.2}}\n")
    result = run_scenario(load_scenario(path), DRY, progress=False)
    m = result.metrics
    assert m["status"] == "error" and "KeyError" in m["reason"] and "l_kneee" in m["reason"]
    assert m["sim_time"] == pytest.approx(0.2, abs=0.01)
    assert len(result.logs["time"]) >= 20  # what was computed before the bug is kept


def _kernel_signatures() -> dict[str, int]:
    """How many compiled (or cache-loaded) signatures each of hydrowalk's numba kernels holds."""
    import sys

    from numba.core.registry import CPUDispatcher

    counts = {}
    for name, module in list(sys.modules.items()):
        if name.startswith("hydrowalk"):
            for attr, value in vars(module).items():
                if isinstance(value, CPUDispatcher):
                    counts[f"{name}.{attr}"] = len(value.signatures)
    return counts


@pytest.mark.skipif(not __import__("hydrowalk.liquid._jit", fromlist=["HAVE_NUMBA"]).HAVE_NUMBA, reason="numba not installed")
def test_warm_up_loads_every_kernel_a_paper_walk_uses_and_leaves_the_state():
    """After ``warm_up`` no kernel is compiled or loaded in the walk: over a step end and the ticks
    within the next step (the state updates, the read-only arrays read from a block's state)."""
    from hydrowalk.builder import build_diagram
    from hydrowalk.liquid.medium import Liquid
    from hydrowalk.runner import simulator_at_start

    scenario = load_scenario("paper", ["duration: 1.2"])
    built = build_diagram(scenario, Environment(name="water_0.5", liquid=Liquid(height=0.5)))
    simulator = simulator_at_start(built, scenario, initialize=False)
    simulator.Initialize()
    context = simulator.get_mutable_context()
    before = [context.get_discrete_state(i).get_value().copy() for i in range(context.num_discrete_state_groups())]
    from hydrowalk.runner import warm_up

    warm_up(built, context)
    after = [context.get_discrete_state(i).get_value() for i in range(context.num_discrete_state_groups())]
    assert all(np.array_equal(a, b) for a, b in zip(before, after, strict=True))
    loaded = _kernel_signatures()
    phase = built.blocks["gait_phase"]
    simulator.AdvanceTo(1.2)
    assert phase.get_output_port(0).Eval(phase.GetMyContextFromRoot(context))[2] >= 1  # a step ended
    assert {k: n for k, n in _kernel_signatures().items() if n != loaded.get(k, 0)} == {}
