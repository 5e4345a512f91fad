"""Integration: the paper's diagram builds, wires every block, and walks a minute in 0.5 m of water."""

from pathlib import Path

import pytest

from hydrowalk.environment import load_environment
from hydrowalk.scenario import load_scenario, resolve_resource


def _env(scenario):
    return load_environment(resolve_resource(scenario.environment, "environments", relative_to=Path(scenario.source)))


def test_the_paper_diagram_builds_and_wires_every_block():
    from hydrowalk.builder import build_diagram

    scenario = load_scenario("diagrams/paper.yaml")
    built = build_diagram(scenario, _env(scenario))
    assert {"combiner", "foot_placement", "compensator", "velocity_controller", "liquid"} <= set(built.blocks)
    tags = {slot: type(cfg).__name__ for slot, cfg in scenario.blocks.items()}
    assert tags["combiner"] == "ReferenceCombiner" and tags["foot_placement"] == "ImmersedIpm"
    assert tags["compensator"] == "ForceFieldCompensator" and tags["velocity_controller"] == "LearnedVelocityTuner"
    # The paper's blocks are wired to their inputs.
    ctx = built.diagram.CreateDefaultContext()
    for slot, port in (
        ("pose_targets", "reference_angles"),
        ("foot_placement", "recovery"),
        ("foot_placement", "swing_foot_reference"),
        ("compensator", "buoyancy_force"),
    ):
        system = built.blocks[slot]
        assert system.GetInputPort(port).HasValue(system.GetMyContextFromRoot(ctx)), (slot, port)


def test_paper_and_coros2010_share_their_common_slots():
    paper = load_scenario("diagrams/paper.yaml")
    coros = load_scenario("diagrams/coros2010.yaml")
    common = set(paper.blocks) & set(coros.blocks)
    assert {
        "sensors",
        "gait_phase",
        "pose_targets",
        "foot_placement",
        "swing_ik",
        "pd",
        "compensator",
        "velocity_controller",
        "torque_limiter",
    } <= common


def test_walks_60_seconds_in_half_a_metre_of_water_at_0_6_m_s():
    """The acceptance walk, in every default test run: paper.yaml at 0.6 m/s in 0.5 m of water for a
    minute (about 100 foot strikes) without falling, at the target speed within 0.03 m/s."""
    from hydrowalk.runner import run_scenario

    scenario = load_scenario("diagrams/paper.yaml", ["duration: 60.0", "environment: water_0.5", "target: {sagittal_speed: 0.6}"])
    m = run_scenario(scenario, _env(scenario), progress=False).metrics
    assert m["status"] == "ok", m["reason"]
    assert m["sim_time"] == pytest.approx(60.0, abs=1e-6)
    assert abs(m["mean_sagittal_speed"] - 0.6) <= 0.03
    assert m["foot_strikes"] >= 80


@pytest.mark.long
@pytest.mark.parametrize("environment", ["water_0.75", "water_1.0"])
def test_walks_20_seconds_in_deep_water_with_the_optimized_gaits(environment):
    """The CMA-ES gaits of controllers/walk_v*_h0.75 / h1.00: above the knee and at hip depth."""
    from hydrowalk.runner import run_scenario

    scenario = load_scenario("diagrams/paper.yaml", ["duration: 20.0", f"environment: {environment}", "target: {sagittal_speed: 0.6}"])
    m = run_scenario(scenario, _env(scenario), progress=False).metrics
    assert m["status"] == "ok", m["reason"]
    assert abs(m["mean_sagittal_speed"] - 0.6) <= 0.03


def test_holds_its_height_where_buoyancy_carries_half_the_weight():
    """In 0.99 m of a 1413 kg/m^3 liquid buoyancy carries about half the 690 N weight, and more as
    the body sinks (a crouched body floats: its mean density is about 1025 kg/m^3). The stance knee,
    weakened with the weight left on the legs, must still hold the walk up: over 5 s the pelvis
    stays within 0.1 m of its 1.03 m start height (docs/ROBUSTNESS.md#deep-dense-liquid-the-stance-knee-gives-way)."""
    from hydrowalk.environment import load_environment
    from hydrowalk.runner import run_scenario

    scenario = load_scenario("diagrams/paper.yaml", ["duration: 5.0", "target: {sagittal_speed: 0.3}"])
    env = load_environment(
        resolve_resource("dry", "environments"), ["liquid: {height: 0.989, profile: [], density: 1412.6, viscosity: 1.444}"]
    )
    result = run_scenario(scenario, env, progress=False)
    assert result.metrics["status"] == "ok", result.metrics["reason"]
    assert min(result.logs["pelvis"][:, 2]) > 0.93


def test_a_reused_paper_diagram_gives_identical_runs():
    """All learning state (combiner weights, IPM offset, learned curves) lives in the context:
    running the same built diagram twice gives the same metrics."""
    from hydrowalk.builder import build_diagram
    from hydrowalk.runner import run_scenario

    scenario = load_scenario("diagrams/paper.yaml", ["duration: 0.8", "environment: water_0.25"])
    env = _env(scenario)
    built = build_diagram(scenario, env)
    keys = ("status", "mean_sagittal_speed", "foot_strikes", "max_swing_foot_height", "energy", "distance")
    a = run_scenario(scenario, env, progress=False, built=built).metrics
    b = run_scenario(scenario, env, progress=False, built=built).metrics
    assert {k: a[k] for k in keys} == {k: b[k] for k in keys}
