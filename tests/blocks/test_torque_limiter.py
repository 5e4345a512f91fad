"""!TorqueLimiter alone: the sum of its inputs clamped to the character file's effort limits, the
start torque blended in by its weight, the latched output one period behind, and the stance hip's
friction-cone bound against the leg's statics from the plant's Jacobians."""

import numpy as np
import pytest
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RotationMatrix
from pydrake.multibody.tree import JacobianWrtVariable

from hydrowalk.control.skeleton import GRAVITY, Skeleton
from hydrowalk.control.torque_limiter import TorqueLimiter
from hydrowalk.errors import ConfigError
from tests.blocks.harness import build_alone, pose_plant, sensors_of


def limits_from_the_character(alone) -> np.ndarray:
    out = np.zeros(alone.plant.num_velocities())
    for spec in alone.model.spec.joints:
        out[alone.model.velocity_slice(spec.name)] = spec.effort_limit
    return out


def test_sum_is_clamped_per_coordinate_and_the_base_gets_nothing():
    alone = build_alone(TorqueLimiter(period=0.0))
    nv = alone.plant.num_velocities()
    rng = np.random.default_rng(0)
    pd, comp, vel = rng.normal(0, 150, (3, nv))
    ctx = alone.context()
    alone.fix(ctx, pd_torque=pd, compensation_torque=comp, velocity_torque=vel)
    limits = limits_from_the_character(alone)
    expected = np.clip(pd + comp + vel, -limits, limits)
    np.testing.assert_allclose(alone.eval(ctx, "applied_generalized_force"), expected, atol=1e-12)
    np.testing.assert_array_equal(alone.eval(ctx, "saturation"), (np.abs(pd + comp + vel) >= limits).astype(float) * (limits > 0))
    # The start block's torque replaces the walk's in proportion to its weight.
    start = rng.normal(0, 20, nv)
    alone.fix(ctx, start_torque=start, start_weight=[0.25])
    np.testing.assert_allclose(
        alone.eval(ctx, "applied_generalized_force"), np.clip(0.75 * (pd + comp + vel) + 0.25 * start, -limits, limits), atol=1e-12
    )


def test_latched_output_holds_the_last_update():
    alone = build_alone(TorqueLimiter(period=1e-3))
    nv = alone.plant.num_velocities()
    ctx = alone.context()
    alone.fix(ctx, pd_torque=np.full(nv, 10.0))
    np.testing.assert_array_equal(alone.eval(ctx, "applied_generalized_force"), 0.0)  # nothing latched yet
    alone.latch(ctx)
    out = alone.eval(ctx, "applied_generalized_force")
    assert out[:6].tolist() == [0.0] * 6 and out[6:] == pytest.approx(np.full(nv - 6, 10.0))
    alone.fix(ctx, pd_torque=np.full(nv, -5.0))
    assert alone.eval(ctx, "applied_generalized_force")[6] == 10.0


LEG = ("upper_leg", "lower_leg", "foot", "toes")
SOLE_Z = -0.033
"""The sole's height in the foot frame: bip.yaml's foot spheres at z = -0.023 with radius 0.01 [m]."""


def leg_statics(alone, side: str, hip_force: np.ndarray, load: float, cop: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(forward friction, sideways friction, ground yaw moment) that hold the posed leg still under
    the hip's generalized forces ``hip_force``, its weight and a ground force of vertical part
    ``load`` at the sole point ``cop`` (foot frame x, y), from the plant's Jacobians; and the
    pelvis's heading d. The leg's hip rows of the equations of motion at rest read
    hip_force + J_c^T F + J_w,foot^T (0, 0, M_z) + sum_b J_b^T m_b g = 0."""
    plant, ctx, model = alone.plant, alone.plant_context, alone.model
    W = plant.world_frame()
    hip = model.velocity_slice(f"{side}_hip")
    foot = model.bodies[f"{side}_foot"].body_frame()
    Jc = plant.CalcJacobianTranslationalVelocity(ctx, JacobianWrtVariable.kV, foot, [cop[0], cop[1], SOLE_Z], W, W)[:, hip]
    Jw = plant.CalcJacobianAngularVelocity(ctx, JacobianWrtVariable.kV, foot, W, W)[:, hip]
    rhs = -np.asarray(hip_force, float) - Jc[2] * load
    for name in LEG:
        body = model.bodies[f"{side}_{name}"]
        Jb = plant.CalcJacobianTranslationalVelocity(ctx, JacobianWrtVariable.kV, body.body_frame(), np.zeros(3), W, W)[:, hip]
        rhs += Jb[2] * body.default_mass() * GRAVITY
    x, y, m_z = np.linalg.solve(np.column_stack([Jc[0], Jc[1], Jw[2]]), rhs)
    pelvis_x = plant.EvalBodyPoseInWorld(ctx, model.bodies["pelvis"]).rotation().matrix()[:, 0]
    d = np.array([pelvis_x[0], pelvis_x[1], 0.0]) / np.hypot(pelvis_x[0], pelvis_x[1])
    lateral = np.cross([0.0, 0.0, 1.0], d)
    return np.array([x * d[0] + y * d[1], x * lateral[0] + y * lateral[1], m_z]), d


def hip_force_for(alone, side: str, forward: float, sideways: float, m_z: float, load: float, cop: np.ndarray) -> np.ndarray:
    """The hip's generalized forces whose statics give these frictions: ``leg_statics`` is linear, so
    solve it from its value at zero and its response to each hip coordinate."""
    base = leg_statics(alone, side, np.zeros(3), load, cop)[0]
    response = np.column_stack([leg_statics(alone, side, e, load, cop)[0] - base for e in np.eye(3)])
    return np.linalg.solve(response, np.array([forward, sideways, m_z]) - base)


def test_friction_bound_keeps_the_stance_hips_forward_friction_within_its_share_of_the_load():
    config = TorqueLimiter(period=0.0, friction_share=0.5, friction_min_load=30.0)
    alone = build_alone(config)
    plant, model = alone.plant, alone.model
    ctx = pose_plant(alone, "walking", height=1.0)
    q = plant.GetPositions(ctx)
    q[:4] = Quaternion(RotationMatrix.MakeZRotation(0.6).ToQuaternion().wxyz()).wxyz()  # a heading off the world axes
    plant.SetPositions(ctx, q)
    skeleton = Skeleton(plant, model)
    nv = plant.num_velocities()
    load, cop = 300.0, np.array([0.02, -0.005])
    sensors = sensors_of(alone, skeleton, foot_force=(load, 35.0), foot_cop=(cop[0], cop[1], 0.0, 0.0))
    hip_l, hip_r = model.velocity_slice("l_hip"), model.velocity_slice("r_hip")
    bound = 0.5 * model.spec.friction * load  # 120 N of the sole's mu = 0.8
    rng = np.random.default_rng(3)
    command = rng.normal(0.0, 20.0, nv)
    command[:6] = 0.0
    out_ctx = alone.context()

    def applied(hip_force: np.ndarray, stance: int = 0, sensor_values: np.ndarray = sensors) -> np.ndarray:
        pd = command.copy()
        pd[hip_l] = hip_force
        alone.fix(out_ctx, pd_torque=pd, sensors=sensor_values, gait_phase=[stance, 0.4, 7, 0.0])
        return alone.eval(out_ctx, "applied_generalized_force")

    for forward in (150.0, -130.0):
        asked = hip_force_for(alone, "l", forward, 40.0, 3.0, load, cop)
        np.testing.assert_allclose(leg_statics(alone, "l", asked, load, cop)[0], [forward, 40.0, 3.0], atol=1e-9)
        out = applied(asked)
        held, d = leg_statics(alone, "l", out[hip_l], load, cop)
        assert held[0] == pytest.approx(np.sign(forward) * bound, abs=1e-9)
        assert held[1] == pytest.approx(40.0, abs=1e-9)  # the sideways friction is left alone
        # Only the hip's torque about the axis across the heading changes: its yaw and roll about d stay.
        Jw = plant.CalcJacobianAngularVelocity(
            ctx, JacobianWrtVariable.kV, model.bodies["l_upper_leg"].body_frame(), plant.world_frame(), plant.world_frame()
        )[:, hip_l]
        change = np.linalg.solve(Jw.T, out[hip_l] - asked)  # world torque on the thigh, generalized force = Jw^T tau
        assert change @ d == pytest.approx(0.0, abs=1e-9) and change[2] == pytest.approx(0.0, abs=1e-9)
        assert np.all(np.abs(asked) < 200.0) and np.all(np.abs(out[hip_l]) < 200.0)  # below the effort limit
        others = np.ones(nv, bool)
        others[hip_l] = False
        np.testing.assert_array_equal(out[others], np.clip(command, -200.0, 200.0)[others])
    # Within the bound, on the other stance, or below the minimum load: as commanded.
    inside = hip_force_for(alone, "l", 100.0, 40.0, 3.0, load, cop)
    np.testing.assert_allclose(applied(inside)[hip_l], inside, atol=1e-12)
    beyond = hip_force_for(alone, "l", 150.0, 40.0, 3.0, load, cop)
    np.testing.assert_allclose(applied(beyond, stance=1)[hip_l], beyond, atol=1e-12)
    light = sensors_of(alone, skeleton, foot_force=(25.0, 300.0), foot_cop=(cop[0], cop[1], 0.0, 0.0))
    np.testing.assert_allclose(applied(beyond, sensor_values=light)[hip_l], beyond, atol=1e-12)
    assert np.all(np.abs(beyond) < 200.0) and np.all(np.abs(command[hip_r]) < 200.0)


def test_friction_bound_is_off_by_default_and_rejects_shares_it_cannot_use():
    inputs, _ = build_alone(TorqueLimiter(period=0.0)).ports()
    assert "gait_phase" not in inputs and "sensors" not in inputs
    for config, key in (
        (TorqueLimiter(friction_share=1.5), "friction_share"),
        (TorqueLimiter(friction_share=0.7, friction_min_load=0.0), "friction_min_load"),
    ):
        with pytest.raises(ConfigError, match=f"test.yaml: blocks.block.{key}"):
            build_alone(config)
