"""!WeightShiftStart (gait initiation from standing) and the two hooks it drives: the
gait clock held by ``start_weight`` and the torque limiter's blend."""

from pathlib import Path

import numpy as np
import pytest
from pydrake.multibody.plant import MultibodyPlant

from hydrowalk.control.gait_phase import GaitPhase, GaitPhaseSystem
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.torque_limiter import TorqueLimiter, TorqueLimiterSystem
from hydrowalk.control.weight_shift_start import WeightShiftStart, WeightShiftStartSystem, weight_shifted_pose
from hydrowalk.errors import ConfigError
from hydrowalk.model.character import load_character
from hydrowalk.model.plant import add_character
from hydrowalk.model.poses import pose_positions


@pytest.fixture(scope="module")
def bare():
    plant = MultibodyPlant(5e-4)
    model = add_character(plant, load_character())
    plant.Finalize()
    return plant, model


def _world(plant, model, q):
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, q)
    feet = [plant.EvalBodyPoseInWorld(ctx, model.bodies[f"{s}_foot"]) for s in "lr"]
    pelvis = plant.EvalBodyPoseInWorld(ctx, model.root)
    com = plant.CalcCenterOfMassPositionInWorld(ctx, [model.instance])
    return feet, pelvis, com


@pytest.mark.parametrize("stance", [0, 1])
def test_shifted_pose_keeps_the_feet_and_moves_the_com_over_the_stance_foot(bare, stance):
    plant, model = bare
    shifted = weight_shifted_pose(model, "standing", stance, 0.6, 0.02)
    feet0, pelvis0, com0 = _world(plant, model, pose_positions(plant, model, "standing"))
    feet1, pelvis1, com1 = _world(plant, model, shifted.q)
    for a, b in zip(feet0, feet1, strict=True):
        np.testing.assert_allclose(b.translation(), a.translation(), atol=1e-3)
        assert np.arccos(np.clip((np.trace(a.rotation().matrix().T @ b.rotation().matrix()) - 1) / 2, -1, 1)) < 2e-3
    assert np.arccos(np.clip((np.trace(pelvis0.rotation().matrix().T @ pelvis1.rotation().matrix()) - 1) / 2, -1, 1)) < 2e-3
    # The COM goal, from the feet alone: 0.6 of the way from their midpoint to the stance foot.
    mid = 0.5 * (feet0[0].translation()[1] + feet0[1].translation()[1])
    expected_y = mid + 0.6 * (feet0[stance].translation()[1] - mid)
    assert com1[1] == pytest.approx(expected_y, abs=2e-3)
    assert com1[0] - com0[0] == pytest.approx(0.02, abs=2e-3)
    assert shifted.com_share == pytest.approx(0.6, abs=0.03)


def test_ramp_and_hand_over_weight(bare):
    plant, model = bare
    cfg = WeightShiftStart(shift_time=0.8, hold_time=0.2, blend_time=0.1)
    system = WeightShiftStartSystem(plant, model, cfg, "test")
    ts = np.linspace(-0.1, 1.3, 1401)
    s = np.array([system.ramp(t) for t in ts])
    assert s[0] == 0 and s[-1] == 1 and np.all(np.diff(s) >= 0)
    assert system.ramp(0.4) == pytest.approx(0.5)
    # Smooth at both ends: no step in the targets' velocity when the shift starts or stops.
    slope = np.gradient(s, ts)
    assert slope[np.searchsorted(ts, 0.0)] < 0.01 and slope[np.searchsorted(ts, 0.8)] < 0.01
    w = np.array([system.weight(t) for t in ts])
    assert np.all(w[ts < 1.0] == 1.0) and np.all(w[ts >= 1.1] == 0.0)
    assert system.weight(1.05) == pytest.approx(0.5)


def test_start_torque_holds_the_standing_pose_at_t0_and_the_ports_are_declared(bare):
    plant, model = bare
    system = WeightShiftStartSystem(plant, model, WeightShiftStart(), "test")
    ins = [system.get_input_port(i).get_name() for i in range(system.num_input_ports())]
    outs = [system.get_output_port(i).get_name() for i in range(system.num_output_ports())]
    assert ins == ["state", "gait_phase"] and outs == ["start_torque", "start_weight"]
    ctx = system.CreateDefaultContext()
    q = pose_positions(plant, model, "standing")
    system.GetInputPort("state").FixValue(ctx, np.concatenate([q, np.zeros(plant.num_velocities())]))
    system.GetInputPort("gait_phase").FixValue(ctx, np.zeros(4))
    np.testing.assert_allclose(system.GetOutputPort("start_torque").Eval(ctx), 0.0, atol=1e-9)
    assert system.GetOutputPort("start_weight").Eval(ctx)[0] == 1.0
    ctx.SetTime(10.0)
    assert system.GetOutputPort("start_weight").Eval(ctx)[0] == 0.0
    np.testing.assert_array_equal(system.GetOutputPort("start_torque").Eval(ctx), 0.0)


@pytest.mark.parametrize(
    "field, value",
    [("shift_time", 0.0), ("blend_time", float("nan")), ("hold_time", -1.0), ("weight_share", 1.5), ("forward_shift", 0.5)],
)
def test_bad_start_settings_name_the_key(bare, field, value):
    plant, model = bare
    with pytest.raises(ConfigError, match=f"blocks.start.{field}"):
        WeightShiftStartSystem(plant, model, WeightShiftStart(**{field: value}), "diagrams/x.yaml: blocks.start")


def test_gait_clock_is_held_while_the_start_is_in_full_control():
    n = 15
    layout = SensorLayout(n)
    system = GaitPhaseSystem(n, GaitPhase(), 0.7)
    ctx = system.CreateDefaultContext()
    sensors = np.zeros(layout.size)
    sensors[layout.foot_force] = [350.0, 350.0]  # both feet loaded: a strike if the clock ran
    system.GetInputPort("sensors").FixValue(ctx, sensors)
    weight = system.GetInputPort("start_weight")
    weight.FixValue(ctx, [1.0])
    for t in np.arange(0.0, 2.05, 0.1):
        ctx.SetTime(t)
        ctx.SetDiscreteState(0, system.EvalUniquePeriodicDiscreteUpdate(ctx).get_vector(0).CopyToVector())
        out = system.get_output_port().Eval(ctx)
        assert out[0] == 0 and out[1] == pytest.approx(0.0) and out[2] == 0 and out[3] == 0
    weight.FixValue(ctx, [0.5])  # the blend has begun: the step clock runs from the last held tick
    ctx.SetTime(2.1)
    ctx.SetDiscreteState(0, system.EvalUniquePeriodicDiscreteUpdate(ctx).get_vector(0).CopyToVector())
    ctx.SetTime(2.35)
    assert system.get_output_port().Eval(ctx)[1] == pytest.approx(0.35 / 0.7)


def test_torque_limiter_blends_walking_and_start_torques_by_the_weight():
    nv = 34
    limits = np.r_[np.zeros(6), np.full(28, 1e3)]
    system = TorqueLimiterSystem(nv, limits, TorqueLimiter(period=0.0))
    ctx = system.CreateDefaultContext()
    rng = np.random.default_rng(1)
    pd, comp, start = rng.normal(0, 50, (3, nv))
    system.GetInputPort("pd_torque").FixValue(ctx, pd)
    system.GetInputPort("compensation_torque").FixValue(ctx, comp)
    system.GetInputPort("start_torque").FixValue(ctx, start)
    out = system.GetOutputPort("applied_generalized_force")
    for w in (0.0, 0.25, 1.0):
        system.GetInputPort("start_weight").FixValue(ctx, [w])
        expected = (1 - w) * (pd + comp) + w * start
        expected[:6] = 0.0
        np.testing.assert_allclose(out.Eval(ctx), expected, atol=1e-12)


def test_walks_away_from_standing_still():
    """The shipped start diagram, 6 s from standing: the weight shift, then steps that carry it forward."""
    from hydrowalk.environment import load_environment
    from hydrowalk.runner import run_scenario
    from hydrowalk.scenario import load_scenario, resolve_resource

    scenario = load_scenario("diagrams/coros2010_start.yaml", ["duration: 6.0"])
    env = load_environment(resolve_resource(scenario.environment, "environments", relative_to=Path(scenario.source)))
    result = run_scenario(scenario, env, progress=False)
    m, logs = result.metrics, result.logs
    assert m["status"] == "ok", m.get("reason")
    steps = logs["gait_phase"][:, 2]
    t = logs["time"]
    assert steps[t < 0.55].max() == 0  # no step while the weight shifts
    assert steps[-1] >= 6
    com = logs["com"]
    assert com[-1, 0] - com[0, 0] > 1.5  # metres walked
    assert abs(com[-1, 1] - com[0, 1]) < 0.3
