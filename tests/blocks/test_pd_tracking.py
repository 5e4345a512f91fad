"""!PdTracking alone: the PD law by hand on a hinge, no torque at the targets, swing-leg targets
taking over the swing hip and knee, and the stance knee weakened by the buoyancy it is fed and bent by the COM's rise."""

import numpy as np
import pytest

from hydrowalk.control.pd_tracking import PdTracking
from hydrowalk.control.pose_targets import JointTargetLayout
from hydrowalk.control.reference import load_reference
from hydrowalk.control.skeleton import GRAVITY
from tests.blocks.harness import REFERENCE, build_alone, pose_plant, sensors_of


@pytest.fixture(scope="module")
def alone():
    return build_alone(PdTracking(gain_scale=0.8))


def targets_at_current_pose(alone) -> np.ndarray:
    """Local (parent-relative) targets equal to the plant's coordinates, the root at the pelvis's rotation."""
    sk = alone.system.skeleton
    L = JointTargetLayout(sk.n_dofs, sk.n_joints)
    out = np.zeros(L.size)
    out[L.q] = alone.plant.GetPositions(alone.plant_context)[7:]
    out[L.strength] = 1.0
    out[L.active] = 1.0
    out[L.root] = alone.plant.EvalBodyPoseInWorld(alone.plant_context, alone.model.root).rotation().matrix().ravel()
    return out


def hinge_axis_in_child(alone, name):
    joint = alone.model.joints[name]
    X_CM = joint.frame_on_child().GetFixedPoseInBodyFrame()
    return X_CM.rotation().matrix() @ joint.revolute_axis()


def test_at_its_targets_with_no_motion_there_is_no_torque(alone):
    pose_plant(alone, q_extra=np.random.default_rng(2).normal(0, 0.05, alone.plant.num_positions() - 7))
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors_of(alone, alone.system.skeleton, foot_force=(700.0, 0.0)), gait_phase=[0, 0.3, 0, 0])
    alone.fix(ctx, joint_targets=targets_at_current_pose(alone))
    np.testing.assert_allclose(alone.eval(ctx, "pd_torque"), 0.0, atol=1e-9)


def test_a_hinge_gets_kp_error_minus_kd_rate_times_its_scale(alone):
    plant, model = alone.plant, alone.model
    ref = load_reference(REFERENCE)
    pose_plant(alone)
    targets = targets_at_current_pose(alone)
    sk = alone.system.skeleton
    L = JointTargetLayout(sk.n_dofs, sk.n_joints)
    iq, iv = model.position_slice("l_elbow").start, model.velocity_slice("l_elbow").start
    targets[L.q][iq - 7] += 0.05
    targets[L.strength.start + sk.j("l_elbow")] = 0.5
    v = np.zeros(plant.num_velocities())
    v[iv] = 0.4
    pose_plant(alone, v=v)
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors_of(alone, sk), gait_phase=[0, 0.3, 0, 0], joint_targets=targets)
    tau = alone.eval(ctx, "pd_torque")
    g = ref.gains["l_elbow"]
    a = hinge_axis_in_child(alone, "l_elbow")
    scale = a @ (np.asarray(g.scale) * a)
    assert tau[iv] == pytest.approx(0.5 * 0.8 * scale * (g.kp * 0.05 - g.kd * 0.4), rel=1e-9)
    # Feet unloaded: the root is not controlled and only the elbow moves.
    assert np.count_nonzero(np.abs(tau) > 1e-9) == 1


def test_swing_leg_targets_replace_the_swing_knee_target(alone):
    plant, model = alone.plant, alone.model
    pose_plant(alone)
    sk = alone.system.skeleton
    targets = targets_at_current_pose(alone)
    q = plant.GetPositions(alone.plant_context)
    knee_q = q[model.position_slice("r_knee")][0]
    hip_q = q[model.position_slice("r_hip")]
    swing = np.r_[1.0, hip_q, knee_q + 0.1, np.zeros(4)]
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors_of(alone, sk), gait_phase=[0, 0.3, 0, 0], joint_targets=targets, swing_leg_targets=swing)
    tau = alone.eval(ctx, "pd_torque")
    g = load_reference(REFERENCE).gains["r_knee"]
    a = hinge_axis_in_child(alone, "r_knee")
    assert tau[model.velocity_slice("r_knee")][0] == pytest.approx(0.8 * g.kp * (a @ (np.asarray(g.scale) * a)) * 0.1, rel=1e-9)
    swing[0] = 0.0  # not valid: the joint targets hold
    alone.fix(ctx, swing_leg_targets=swing)
    assert abs(alone.eval(ctx, "pd_torque")[model.velocity_slice("r_knee")][0]) < 1e-9


@pytest.mark.parametrize("exponent", [1.0, 2.0])
def test_the_stance_knee_carries_the_weight_share_buoyancy_leaves(exponent):
    cfg = PdTracking(stance_knee_weight_exponent=exponent, stance_knee_full_weight_share=0.85)
    alone = build_alone(cfg)
    plant, model = alone.plant, alone.model
    pose_plant(alone)
    sk = alone.system.skeleton
    L = JointTargetLayout(sk.n_dofs, sk.n_joints)
    targets = targets_at_current_pose(alone)
    iv = model.velocity_slice("l_knee").start
    targets[L.q][model.position_slice("l_knee").start - 7] += 0.05
    weight = plant.CalcTotalMass(alone.plant_context, [model.instance]) * GRAVITY
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors_of(alone, sk), gait_phase=[0, 0.3, 0, 0], joint_targets=targets)
    dry = alone.eval(ctx, "pd_torque")[iv]
    for lift_share in (0.1, 0.4):
        buoyancy = np.zeros(3 * sk.n_bodies)
        buoyancy[2] = lift_share * weight  # all on one body: only the total counts
        alone.fix(ctx, buoyancy_force=buoyancy)
        share = 1.0 - lift_share
        assert alone.eval(ctx, "pd_torque")[iv] == pytest.approx(dry * min(share / 0.85, 1.0) ** exponent, rel=1e-9)


@pytest.mark.parametrize("stance", [0, 1])
def test_the_stance_knee_bends_by_c_times_the_com_rise_while_its_foot_is_loaded(stance):
    c = 300.0
    plain, damped = build_alone(PdTracking()), build_alone(PdTracking(stance_knee_rise_damping=c))
    model = damped.model
    knee = model.velocity_slice(("l_knee", "r_knee")[stance]).start
    loaded = (700.0, 0.0) if stance == 0 else (0.0, 700.0)
    for v_z, foot_force, added in ((0.4, loaded, c * 0.4), (-0.3, loaded, 0.0), (0.4, (3.0, 3.0), 0.0)):
        tau = {}
        for name, alone in (("plain", plain), ("damped", damped)):
            v = np.zeros(alone.plant.num_velocities())
            v[5] = v_z  # the floating base's vertical velocity: every body, and the COM, rises at v_z
            pose_plant(alone, v=v)
            ctx = alone.context()
            sensors = sensors_of(alone, alone.system.skeleton, foot_force=foot_force)
            assert sensors[alone.system._sl.com_velocity][2] == pytest.approx(v_z)
            alone.fix(ctx, sensors=sensors, gait_phase=[stance, 0.3, 0, 0], joint_targets=targets_at_current_pose(alone))
            tau[name] = alone.eval(ctx, "pd_torque")
        difference = tau["damped"] - tau["plain"]
        assert difference[knee] == pytest.approx(added, rel=1e-12)
        difference[knee] = 0.0
        np.testing.assert_allclose(difference, 0.0, atol=1e-9)
