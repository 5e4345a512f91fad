"""Integration: the Coros 2010 diagram walks on dry ground (long: about a minute of wall time)."""

import pytest

from hydrowalk.environment import load_environment
from hydrowalk.runner import run_scenario
from hydrowalk.scenario import load_scenario, resolve_resource


def test_the_coros2010_diagram_builds_and_wires_every_block():
    from hydrowalk.builder import build_diagram

    scenario = load_scenario("diagrams/coros2010.yaml")
    from pathlib import Path

    env = load_environment(resolve_resource(scenario.environment, "environments", relative_to=Path(scenario.source)))
    built = build_diagram(scenario, env)
    assert set(built.blocks) == {
        "sensors",
        "gait_phase",
        "combiner",
        "pose_targets",
        "foot_placement",
        "swing_ik",
        "pd",
        "compensator",
        "velocity_controller",
        "torque_limiter",
        "liquid",
        "joint_limits",
    }


@pytest.mark.long
def test_walks_20_seconds_at_0_6_m_s_on_dry_ground():
    from pathlib import Path

    scenario = load_scenario("diagrams/coros2010.yaml", ["duration: 20.0", "target: {sagittal_speed: 0.6}"])
    env = load_environment(resolve_resource(scenario.environment, "environments", relative_to=Path(scenario.source)))
    result = run_scenario(scenario, env, progress=False)
    m = result.metrics
    assert m["status"] == "ok", m["reason"]
    assert m["foot_strikes"] >= 25
    assert abs(m["mean_sagittal_speed"] - 0.6) < 0.1
    assert abs(m["lateral_drift"]) < 0.5


def test_sensors_block_matches_the_plant():
    from pathlib import Path

    import numpy as np

    from hydrowalk.builder import build_diagram
    from hydrowalk.control.sensors import sensors_from_plant
    from hydrowalk.model.poses import set_start_state

    scenario = load_scenario("diagrams/coros2010.yaml")
    env = load_environment(resolve_resource(scenario.environment, "environments", relative_to=Path(scenario.source)))
    built = build_diagram(scenario, env)
    ctx = built.diagram.CreateDefaultContext()
    pc = built.plant.GetMyMutableContextFromRoot(ctx)
    set_start_state(built.plant, pc, built.model, "walking", 0.0, 0.7, 0.01, 0)
    sensors = built.blocks["sensors"]
    out = sensors.GetOutputPort("sensors").Eval(sensors.GetMyContextFromRoot(ctx))
    layout = sensors.layout
    ref = sensors_from_plant(built.plant, pc, sensors.skeleton)
    np.testing.assert_allclose(out[: layout.foot_force.start], ref[: layout.foot_force.start], atol=1e-12)
    # The stance (left) foot rests on the floor: it carries load, the swing foot none.
    force = out[layout.foot_force]
    assert force[1] == 0.0


def test_the_sensors_centre_of_pressure_is_under_the_com_when_standing_still():
    """Statics: a body at rest on flat ground has its centre of pressure (both feet, weighted by
    their loads) under its centre of mass, and its feet carry its weight."""
    import numpy as np
    from pydrake.systems.analysis import Simulator

    from hydrowalk.builder import build_diagram
    from hydrowalk.environment import Environment
    from hydrowalk.model.poses import set_start_state

    scenario = load_scenario("standing", ["blocks: {sensors: !CharacterSensors {}}"])
    built = build_diagram(scenario, Environment(name="dry"))
    simulator = Simulator(built.diagram)
    start = scenario.start
    plant_context = built.plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    set_start_state(built.plant, plant_context, built.model, start.pose, start.x, 0.0, 0.0, 0)
    simulator.AdvanceTo(10.0)  # the standing PD's sway has died out by then
    sensors = built.blocks["sensors"]
    sensor_context = sensors.GetMyContextFromRoot(simulator.get_context())
    sv = sensors.layout.unpack(sensors.GetOutputPort("sensors").Eval(sensor_context))
    sk = sensors.skeleton
    assert sv.foot_force.sum() == pytest.approx(sk.total_mass * 9.81, rel=0.02)
    assert np.abs(sv.com_velocity).max() < 0.01
    points = []
    for side, name in enumerate(("l_foot", "r_foot")):
        b = sk.b(name)
        assert sv.foot_force[side] > 100.0
        # Each foot's CoP lies on its sole: x between the heel spheres and the toes' spheres, |y| <= 0.035 (bip.yaml).
        cop = sv.foot_cop[2 * side : 2 * side + 2]
        assert -0.08 - 1e-9 <= cop[0] <= 0.105 + 1e-9 and abs(cop[1]) <= 0.035 + 1e-9
        points.append(sv.p[b] + sv.R[b] @ np.array([cop[0], cop[1], -0.033]))
    combined = (sv.foot_force[0] * points[0] + sv.foot_force[1] * points[1]) / sv.foot_force.sum()
    np.testing.assert_allclose(combined[:2], sv.com[:2], atol=0.001)
