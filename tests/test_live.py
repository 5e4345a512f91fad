"""``hydrowalk live`` without a browser: the controls block through its ports, the liquid following
it inside the live diagram, a ball thrown by a button event, a fall and Reset."""

import io
import json
import math

import msgpack
import numpy as np
import pytest
from pydrake.geometry import Meshcat
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from hydrowalk.environment import load_environment
from hydrowalk.live.controls import (
    BALL_SPEED,
    CORONAL,
    DENSITY,
    SAGITTAL,
    SLIDERS,
    THROW,
    VISCOSITY,
    WATER_HEIGHT,
    ControlValues,
    LiveControlsSystem,
)
from hydrowalk.live.simulation import LOG_FIELDS, LiveOptions, LiveSimulation
from hydrowalk.scenario import load_scenario, resolve_resource
from hydrowalk.targets import commanded_target, target_at

GRAVITY = 9.81


def _inject(meshcat: Meshcat, **message) -> None:
    """What the page sends when a user moves a slider or clicks a button."""
    meshcat._InjectWebsocketMessage(msgpack.packb(message))


@pytest.fixture(scope="module")
def meshcat() -> Meshcat:
    return Meshcat()


def _controls_diagram(meshcat: Meshcat, rate: float):
    builder = DiagramBuilder()
    controls = builder.AddSystem(LiveControlsSystem(meshcat, ControlValues(0.6, 0.0, 0.5, 1000.0, 1.0, 5.4), 0.12, rate, 0.01))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = controls.GetMyContextFromRoot(simulator.get_mutable_context())
    return controls, simulator, context


def test_controls_put_exact_labels_keys_and_ranges_on_the_page(meshcat):
    _controls_diagram(meshcat, 0.0)
    assert {SAGITTAL, CORONAL, WATER_HEIGHT, DENSITY, VISCOSITY, BALL_SPEED} <= set(meshcat.GetSliderNames())
    assert set(THROW.values()) <= set(meshcat.GetButtonNames())
    assert SLIDERS[SAGITTAL][:2] == (0.0, 1.2) and SLIDERS[CORONAL][:2] == (-0.3, 0.3)
    assert SLIDERS[WATER_HEIGHT][:2] == (0.0, 1.2) and SLIDERS[DENSITY][:2] == (500.0, 2000.0)
    assert SLIDERS[VISCOSITY][:2] == (0.5, 6.0) and SLIDERS[BALL_SPEED][:2] == (2.0, 8.0)
    assert SLIDERS[SAGITTAL][3:] == ("ArrowDown", "ArrowUp") and SLIDERS[CORONAL][3:] == ("ArrowRight", "ArrowLeft")
    # A slider set beyond its range reads back clamped, so the block never outputs more than the page allows.
    meshcat.SetSliderValue(SAGITTAL, 5.0)
    assert meshcat.GetSliderValue(SAGITTAL) == pytest.approx(1.2)


def test_controls_output_the_slider_values(meshcat):
    controls, simulator, context = _controls_diagram(meshcat, 0.0)
    values = {SAGITTAL: 0.45, CORONAL: -0.15, WATER_HEIGHT: 0.85, DENSITY: 1450.0, VISCOSITY: 3.5, BALL_SPEED: 6.4}
    for label, value in values.items():
        meshcat.SetSliderValue(label, value)
    simulator.Initialize()
    np.testing.assert_allclose(controls.GetOutputPort("target").Eval(context), [0.45, -0.15, 0.12])
    np.testing.assert_allclose(controls.GetOutputPort("liquid_parameters").Eval(context), [0.85, 1450.0, 3.5])
    np.testing.assert_allclose(controls.GetOutputPort("ball_throws").Eval(context), [0, 0, 0, 0, 6.4])
    # A change reaches the outputs at the next poll, not before.
    meshcat.SetSliderValue(WATER_HEIGHT, 0.3)
    assert controls.GetOutputPort("liquid_parameters").Eval(context)[0] == pytest.approx(0.85)
    simulator.AdvanceTo(0.015)
    assert controls.GetOutputPort("liquid_parameters").Eval(context)[0] == pytest.approx(0.3)
    # Clicks count from the initialization, per direction.
    for _ in range(2):
        _inject(meshcat, type="button", name=THROW["left"])
    _inject(meshcat, type="button", name=THROW["back"])
    simulator.AdvanceTo(0.03)
    np.testing.assert_allclose(controls.GetOutputPort("ball_throws").Eval(context), [0, 1, 2, 0, 6.4])


def test_controls_ramp_the_target_speed_like_a_schedule(meshcat):
    rate = 0.5
    controls, simulator, context = _controls_diagram(meshcat, rate)
    meshcat.SetSliderValue(SAGITTAL, 0.2)
    meshcat.SetSliderValue(CORONAL, 0.0)
    simulator.Initialize()
    simulator.AdvanceTo(1.0)
    assert controls.GetOutputPort("target").Eval(context)[0] == pytest.approx(0.2)  # start values, no ramp
    meshcat.SetSliderValue(SAGITTAL, 1.0)
    meshcat.SetSliderValue(CORONAL, -0.3)
    simulator.AdvanceTo(1.6)
    # From 0.2 toward 1.0 at 0.5 m/s per s since the first poll after 1.0 s (within one 0.01 s poll).
    sag, cor, _ = controls.GetOutputPort("target").Eval(context)
    assert sag == pytest.approx(0.2 + rate * 0.6, abs=rate * 0.011)
    assert cor == pytest.approx(-0.3)  # the ramp reaches -0.3 after 0.6 s
    simulator.AdvanceTo(3.0)
    assert controls.GetOutputPort("target").Eval(context)[0] == pytest.approx(1.0)


def test_controls_walk_in_like_a_run_then_follow_the_sliders(meshcat):
    """With the diagram's walk-in (0.6 m/s until 5 s, then 0.25 m/s per s) the target is what
    ``hydrowalk run`` commands for the sliders' speeds; once it has caught up, a slider jumps."""
    builder = DiagramBuilder()
    start = ControlValues(0.6, 0.0, 0.5, 1000.0, 1.0, 5.4)
    controls = builder.AddSystem(LiveControlsSystem(meshcat, start, 0.12, 0.0, 0.01, walk_in=(0.6, 5.0, 0.25)))
    simulator = Simulator(builder.Build())
    context = controls.GetMyContextFromRoot(simulator.get_mutable_context())
    meshcat.SetSliderValue(SAGITTAL, 0.4)
    meshcat.SetSliderValue(CORONAL, 0.1)
    simulator.Initialize()
    simulator.AdvanceTo(2.0)
    meshcat.SetSliderValue(SAGITTAL, 0.2)  # moved during the walk-in: held until it ends
    expected = {4.0: (0.6, 0.0), 5.2: (0.55, 0.05), 6.0: (0.35, 0.1), 6.65: (0.2, 0.1)}
    scenario = load_scenario("paper", ["target: {sagittal_speed: 0.2, coronal_speed: 0.1, step_width: 0.12}"])
    commanded = commanded_target(scenario)
    assert scenario.start.approach_speed == 0.6 and scenario.start.approach_time == 5.0 and scenario.start.approach_rate == 0.25
    for t, speeds in expected.items():
        simulator.AdvanceTo(t)
        target = controls.GetOutputPort("target").Eval(context)
        np.testing.assert_allclose(target, [*speeds, 0.12], atol=1e-12)
        np.testing.assert_allclose(target, target_at(commanded, t), atol=1e-12)
    meshcat.SetSliderValue(SAGITTAL, 0.9)
    simulator.AdvanceTo(6.7)
    assert controls.GetOutputPort("target").Eval(context)[0] == pytest.approx(0.9)


def test_controls_without_a_meshcat_hold_their_start_values():
    builder = DiagramBuilder()
    controls = builder.AddSystem(LiveControlsSystem(None, ControlValues(0.7, 0.1, 0.4, 1200.0, 2.0, 5.0)))
    simulator = Simulator(builder.Build())
    context = controls.GetMyContextFromRoot(simulator.get_mutable_context())
    simulator.AdvanceTo(0.1)
    np.testing.assert_allclose(controls.GetOutputPort("target").Eval(context), [0.7, 0.1, 0.1])
    np.testing.assert_allclose(controls.GetOutputPort("liquid_parameters").Eval(context), [0.4, 1200.0, 2.0])


@pytest.fixture(scope="module")
def simulation(meshcat):
    scenario = load_scenario("paper", [])
    environment = load_environment(resolve_resource("live_pool", "environments"))
    log = io.StringIO()
    live = LiveSimulation(scenario, environment, meshcat, LiveOptions(rate=0.0, balls=3), log)
    live.log_text = log
    return live


def _set_start_sliders(simulation, meshcat):
    for label, value in {SAGITTAL: 0.6, CORONAL: 0.0, WATER_HEIGHT: 0.5, DENSITY: 1000.0, VISCOSITY: 1.0, BALL_SPEED: 5.4}.items():
        meshcat.SetSliderValue(label, value)
    simulation.reset()


def test_the_live_liquid_follows_the_sliders(simulation, meshcat):
    """LiquidForces in the live diagram takes height, density and viscosity from the controls:
    its buoyancy is the slider's density times g times its immersed volume, and deeper water
    immerses more of the character."""
    _set_start_sliders(simulation, meshcat)
    liquid = simulation.liquid
    context = liquid.GetMyContextFromRoot(simulation.context)
    shallow = float(np.sum(liquid.GetOutputPort("immersed_volume").Eval(context)))
    meshcat.SetSliderValue(WATER_HEIGHT, 0.9)
    meshcat.SetSliderValue(DENSITY, 1500.0)
    meshcat.SetSliderValue(VISCOSITY, 4.0)
    simulation.advance(0.02)
    np.testing.assert_allclose(liquid.GetOutputPort("liquid_state").Eval(context), [0.9, 1500.0, 4.0])
    volume = liquid.GetOutputPort("immersed_volume").Eval(context)
    buoyancy = liquid.GetOutputPort("buoyancy_force").Eval(context).reshape(-1, 3)
    assert np.sum(volume) > shallow + 0.005  # 0.4 m more water on the legs and hips
    np.testing.assert_allclose(buoyancy[:, 2], 1500.0 * GRAVITY * volume, rtol=1e-3)
    np.testing.assert_allclose(simulation.liquid_state(), [0.9, 1500.0, 4.0])


def test_a_button_click_throws_a_ball_from_that_side(simulation, meshcat):
    _set_start_sliders(simulation, meshcat)
    meshcat.SetSliderValue(BALL_SPEED, 6.0)
    simulation.advance(0.1)
    _inject(meshcat, type="button", name=THROW["left"])
    simulation.advance(0.02)  # the controls poll, then the simulation places a parked ball
    assert simulation.balls_thrown == 1
    plant, pc = simulation.built.plant, simulation.plant_context
    ball = next(b for b in simulation.built.balls if b.push.direction == "left")
    torso = simulation.built.model.bodies["torso"]
    p_ball = plant.EvalBodyPoseInWorld(pc, ball.body).translation()
    v_ball = plant.EvalBodySpatialVelocityInWorld(pc, ball.body).translational()
    R = plant.EvalBodyPoseInWorld(pc, simulation.built.model.root).rotation().matrix()
    heading = math.atan2(R[1, 0], R[0, 0])
    left = np.array([-math.sin(heading), math.cos(heading)])
    p_torso = plant.EvalBodyPoseInWorld(pc, torso).translation()
    v_torso = plant.EvalBodySpatialVelocityInWorld(pc, torso).translational()
    aim = p_torso[:2] + (1.0 / 6.0) * v_torso[:2]  # where the torso will be when the ball arrives
    np.testing.assert_allclose(p_ball[:2] - aim, 1.0 * left, atol=1e-9)
    np.testing.assert_allclose(v_ball[:2], -6.0 * left, atol=1e-9)
    assert v_ball[2] == pytest.approx(0.5 * GRAVITY / 6.0)  # rises to fall back to the torso's height
    simulation.advance(0.4)
    v_after = plant.EvalBodySpatialVelocityInWorld(pc, ball.body).translational()
    assert float(np.dot(v_after[:2], -left)) < 5.0, "the ball has hit the character and slowed"


def test_a_fall_holds_the_run_until_reset(simulation, meshcat):
    _set_start_sliders(simulation, meshcat)
    plant, pc, model = simulation.built.plant, simulation.plant_context, simulation.built.model
    start_q = plant.GetPositions(pc, model.instance).copy()
    simulation.advance(0.1)
    pelvis = plant.GetFreeBodyPose(pc, model.root)
    plant.SetFreeBodyPose(pc, model.root, type(pelvis)(pelvis.rotation(), pelvis.translation() - [0, 0, 0.6]))
    simulation.advance(0.05)
    assert simulation.status == "fell" and "pelvis" in simulation.reason
    frozen = simulation.time
    simulation.advance(0.2)
    assert simulation.time == frozen, "a fallen run waits for Reset"
    line = json.loads(simulation.log_text.getvalue().splitlines()[-1])
    assert tuple(line)[: len(LOG_FIELDS)] == LOG_FIELDS and line["status"] == "fell"
    meshcat.SetSliderValue(SAGITTAL, 0.4)
    simulation.reset()
    assert simulation.status == "ok" and simulation.time == 0.0 and simulation.balls_thrown == 0
    np.testing.assert_allclose(plant.GetPositions(pc, model.instance), start_q, atol=1e-12)
    assert simulation.controls.slider_values()[0] == pytest.approx(0.4), "Reset keeps the sliders' current values"
    # and starts as `hydrowalk run paper --speed 0.4` does: behind the diagram's walk-in.
    run = load_scenario("paper", ["target: {sagittal_speed: 0.4}"])
    np.testing.assert_allclose(simulation.target()[:2], target_at(commanded_target(run), 0.0)[:2])
    assert simulation.target()[0] == pytest.approx(run.start.approach_speed)
    simulation.advance(0.05)
    assert simulation.status == "ok"


def test_the_readout_replaces_only_changed_rows_and_holds_while_paused(simulation, meshcat):
    _set_start_sliders(simulation, meshcat)
    simulation.advance(0.05)
    simulation.update_readout()
    rows = list(simulation._readout)
    assert rows[0] == "Status: ok" and set(rows) <= set(meshcat.GetButtonNames())
    # A new liquid replaces its row and every row below it (added again, they follow it), and
    # keeps the status row.
    meshcat.SetSliderValue(DENSITY, 1200.0)
    simulation.advance(0.05)
    simulation.update_readout()
    assert simulation._readout[0] == rows[0] and simulation._readout[1] != rows[1] and "1200 kg/m^3" in simulation._readout[1]
    names = set(meshcat.GetButtonNames())
    assert rows[1] not in names and set(simulation._readout) <= names, "the old liquid row is gone, the rows are all on the page"
    # Paused, the rate row no longer follows the falling rate: nothing changes on the page.
    simulation.poll_buttons()
    _inject(meshcat, type="button", name="Pause")
    simulation.poll_buttons()
    simulation.update_readout()
    paused = list(simulation._readout)
    assert paused[0] == "Status: paused"
    simulation.real_time_rate = 0.01234
    simulation.update_readout()
    assert simulation._readout == paused
    _inject(meshcat, type="button", name="Pause")
    simulation.poll_buttons()
    simulation.update_readout()
    assert "0.01x" in simulation._readout[-1], "running again, the rate row shows the rate"
