"""!SwingIk alone: the swing hip and knee targets put the ankle on the target (plant kinematics),
and their rates move it with the target's velocity (plant Jacobian)."""

import numpy as np
import pytest
from pydrake.multibody.tree import JacobianWrtVariable

from hydrowalk.control.swing_ik import SwingIk
from tests.blocks.harness import build_alone, pose_plant, sensors_of


@pytest.fixture(scope="module")
def alone():
    return build_alone(SwingIk())


def ankle_in_world(alone, side: str) -> np.ndarray:
    joint = alone.model.joints[f"{side}_ankle"]
    return alone.plant.CalcPointsPositions(
        alone.plant_context, joint.frame_on_parent(), np.zeros((3, 1)), alone.plant.world_frame()
    ).ravel()


@pytest.mark.parametrize("stance, side", [(0, "r"), (1, "l")])
def test_ankle_reaches_the_target_and_follows_its_velocity(alone, stance, side):
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    pose_plant(alone)
    q0 = plant.GetPositions(pc).copy()
    sensors = sensors_of(alone, alone.system.skeleton)
    hip = plant.CalcPointsPositions(pc, model.joints[f"{side}_hip"].frame_on_parent(), np.zeros((3, 1)), plant.world_frame()).ravel()
    target = hip + np.array([0.18, 0.03 if side == "l" else -0.03, -0.78])
    velocity = np.array([0.4, 0.05, 0.3])
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors, gait_phase=[stance, 0.5, 0, 0], swing_foot_target=np.r_[target, velocity])
    out = alone.eval(ctx, "swing_leg_targets")
    assert out[0] == 1.0
    hip_q, knee_q = model.position_slice(f"{side}_hip"), model.position_slice(f"{side}_knee")
    hip_v, knee_v = model.velocity_slice(f"{side}_hip"), model.velocity_slice(f"{side}_knee")
    q = q0.copy()
    q[hip_q], q[knee_q] = out[1:4], out[4]
    plant.SetPositions(pc, q)
    assert np.linalg.norm(ankle_in_world(alone, side) - target) < 1e-3
    # Rates: the hip's are the ball joint's velocities, the knee's its hinge rate; J v = target velocity.
    v = np.zeros(plant.num_velocities())
    v[hip_v], v[knee_v] = out[5:8], out[8]
    J = plant.CalcJacobianTranslationalVelocity(
        pc, JacobianWrtVariable.kV, model.joints[f"{side}_ankle"].frame_on_parent(), np.zeros(3), plant.world_frame(), plant.world_frame()
    )
    np.testing.assert_allclose(J @ v, velocity, atol=0.02)
    plant.SetPositions(pc, q0)


def test_an_unreachable_target_stretches_the_leg_towards_it_and_rates_are_bounded(alone):
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    pose_plant(alone)
    q0 = plant.GetPositions(pc).copy()
    hip = plant.CalcPointsPositions(pc, model.joints["r_hip"].frame_on_parent(), np.zeros((3, 1)), plant.world_frame()).ravel()
    far = hip + np.array([0.4, 0.0, -1.5])
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors_of(alone, alone.system.skeleton), gait_phase=[0, 0.5, 0, 0], swing_foot_target=np.r_[far, 50.0, 0, 0])
    out = alone.eval(ctx, "swing_leg_targets")
    q = q0.copy()
    q[model.position_slice("r_hip")], q[model.position_slice("r_knee")] = out[1:4], out[4]
    plant.SetPositions(pc, q)
    ankle = ankle_in_world(alone, "r")
    direction = (far - hip) / np.linalg.norm(far - hip)
    np.testing.assert_allclose((ankle - hip) / np.linalg.norm(ankle - hip), direction, atol=1e-6)
    assert np.all(np.abs(out[5:]) <= SwingIk().max_rate + 1e-12)
    plant.SetPositions(pc, q0)


def test_before_the_start_phase_there_is_no_target(alone):
    lagged = build_alone(SwingIk(start_phase=0.3))
    pose_plant(lagged)
    ctx = lagged.context()
    lagged.fix(ctx, sensors=sensors_of(lagged, lagged.system.skeleton), gait_phase=[0, 0.2, 0, 0], swing_foot_target=np.r_[0.2, -0.1, 0.2, 0, 0, 0])
    np.testing.assert_array_equal(lagged.eval(ctx, "swing_leg_targets"), 0.0)
