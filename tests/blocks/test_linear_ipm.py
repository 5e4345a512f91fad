"""!LinearIpm alone: the inverted-pendulum closed form for the placement, the swing profile
between lift-off and placement, and the target's velocity from the COM's."""

import numpy as np
import pytest

from hydrowalk.control.linear_ipm import LinearIpm
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import GRAVITY
from tests.blocks.harness import build_alone, pose_plant, sensors_of

CONFIG = LinearIpm(alpha=0.05, alpha_coronal=0.1, sagittal_limits=[-1.0, 1.0], coronal_limits=[-1.0, 1.0])


@pytest.fixture(scope="module")
def alone():
    return build_alone(CONFIG)


def ankle(alone, side: str) -> np.ndarray:
    plant = alone.plant
    frame = alone.model.joints[f"{side}_ankle"].frame_on_parent()
    return plant.CalcPointsPositions(alone.plant_context, frame, np.zeros((3, 1)), plant.world_frame()).ravel()


@pytest.mark.parametrize("stance", [0, 1])
def test_placement_is_the_ipm_closed_form_and_the_profile_interpolates_from_lift_off(alone, stance):
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    v = np.zeros(plant.num_velocities())
    v[3:6] = [0.8, 0.1, 0.0]
    pose_plant(alone, v=v)
    sk = alone.system.skeleton
    sensors = sensors_of(alone, sk)
    sv = SensorLayout(sk.n_bodies).unpack(sensors)
    swing = "rl"[stance]
    lift_off = ankle(alone, swing)
    target = np.array([0.6, 0.05, 0.12])
    ctx = alone.context()
    # Latch the lift-off at a step event, then evaluate mid-step with a hand-made profile.
    alone.fix(ctx, sensors=sensors, gait_phase=[stance, 0.0, 1.0, 1.0], target=target, swing_foot_reference=[0.1, 0.0, 0.1, 0.0])
    alone.latch(ctx)
    h_lift, s = 0.07, 0.4
    alone.fix(ctx, gait_phase=[stance, 0.5, 1.0, 0.0], swing_foot_reference=[h_lift, s, h_lift, s])
    out = alone.eval(ctx, "swing_foot_target")
    com = plant.CalcCenterOfMassPositionInWorld(pc, [model.instance])
    foot = plant.EvalBodyPoseInWorld(pc, model.bodies[("l_foot", "r_foot")[stance]]).translation()
    h = com[2] - foot[2]
    d = np.array([0.8, 0.1]) * np.sqrt(h / GRAVITY + np.array([0.8, 0.1]) ** 2 / (4 * GRAVITY**2))
    outward = -1.0 if stance == 0 else 1.0
    P = com[:2] + np.array([d[0] - 0.05 * target[0], d[1] - 0.1 * target[1] + outward * 0.5 * target[2]])
    np.testing.assert_allclose(out[:2], (1 - s) * lift_off[:2] + s * P, atol=1e-9)
    # Height: the profile's lift above the resting ankle height; one more centimetre of lift, one more centimetre.
    alone.fix(ctx, swing_foot_reference=[h_lift + 0.01, s, h_lift + 0.01, s])
    assert alone.eval(ctx, "swing_foot_target")[2] - out[2] == pytest.approx(0.01, abs=1e-12)
    # Velocity: the placement moves with the COM (constant profile): s v_COM horizontally.
    np.testing.assert_allclose(out[3:5], s * sv.com_velocity[:2], atol=1e-9)
    assert out[5] == pytest.approx(0.0, abs=1e-9)
    # A rising profile: vertical velocity (h1 - h0) / 1 ms.
    alone.fix(ctx, swing_foot_reference=[h_lift, s, h_lift + 0.002, s])
    assert alone.eval(ctx, "swing_foot_target")[5] == pytest.approx(2.0, rel=1e-9)


def test_limits_bound_the_offset_from_the_com(alone):
    bounded = build_alone(LinearIpm(sagittal_limits=[-0.3, 0.25], coronal_limits=[-0.1, 0.2]))
    plant, model, pc = bounded.plant, bounded.model, bounded.plant_context
    v = np.zeros(plant.num_velocities())
    v[3:6] = [3.0, -2.0, 0.0]  # far past both bounds: sagittal ahead, coronal towards the swing side
    pose_plant(bounded, v=v)
    ctx = bounded.context()
    sensors = sensors_of(bounded, bounded.system.skeleton)
    bounded.fix(ctx, sensors=sensors, gait_phase=[0, 1.0, 0, 1.0], target=[0.0, 0.0, 0.0], swing_foot_reference=[0.0, 1.0, 0.0, 1.0])
    out = bounded.eval(ctx, "swing_foot_target")
    com = plant.CalcCenterOfMassPositionInWorld(pc, [model.instance])
    np.testing.assert_allclose(out[:2] - com[:2], [0.25, -0.2], atol=1e-9)
