"""!PdTracking alone: the PD law by hand on a hinge, no torque at the targets, swing-leg targets
taking over the swing hip and knee, and the stance knee weakened by the buoyancy it is fed and bent by the COM's rise; the shallow twist bound only in a liquid thicker than its drag baseline."""

import numpy as np
import pytest

from hydrowalk.control.pd_tracking import PdTracking
from hydrowalk.control.pose_targets import JointTargetLayout
from hydrowalk.control.reference import load_reference
from hydrowalk.control.skeleton import GRAVITY
from hydrowalk.errors import ConfigError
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


def test_the_shallow_twist_bound_holds_only_in_a_liquid_thicker_than_the_drag_baseline():
    """shallow_drag_baseline D: with w = 1 (a zero buoyancy_force) the shallow bound b is in force
    exactly where the liquid_state's density x viscosity is above D, so pd_torque is the one of
    swing_twist_excess_bound = b there and the one of no bound at D, below it and without liquid_state.
    The swing (right) thigh is twisted past b both ways and the root's target turned 0.5 rad, so
    the stance sole's grip leaves an excess to hand over that twists one of them further."""
    b, D = 0.8, 1000.0
    configs = {
        "unbounded": PdTracking(yaw_excess_to_swing_hip=True),
        "bounded": PdTracking(yaw_excess_to_swing_hip=True, swing_twist_excess_bound=b),
        "thick": PdTracking(yaw_excess_to_swing_hip=True, shallow_swing_twist_excess_bound=b, shallow_drag_baseline=D),
    }
    blocks = {name: build_alone(cfg) for name, cfg in configs.items()}
    first = blocks["unbounded"]
    plant, model = first.plant, first.model
    sk = first.system.skeleton
    L = JointTargetLayout(sk.n_dofs, sk.n_joints)
    twist_q = model.position_slice("r_hip").start + 2
    cases = [
        ((1000.0, 1.0), False),  # water: density x viscosity = D
        ((1000.0, 1.001), True),
        ((900.0, 1.2), True),  # 1080
        ((1100.0, 0.9), False),  # 990
        ((1250.0, 0.8), False),  # 1000
        (None, False),
    ]
    differs = []
    for twist in (-b - 0.3, b + 0.3):
        q_extra = np.zeros(plant.num_positions() - 7)
        q_extra[twist_q - 7] = twist
        outs = {}
        for name, alone in blocks.items():
            pose_plant(alone, q_extra=q_extra)
            targets = targets_at_current_pose(alone)
            yaw = np.array([[np.cos(0.5), -np.sin(0.5), 0.0], [np.sin(0.5), np.cos(0.5), 0.0], [0.0, 0.0, 1.0]])
            targets[L.root] = (yaw @ targets[L.root].reshape(3, 3)).ravel()
            sensors = sensors_of(alone, sk, foot_force=(400.0, 0.0), heel_toe_force=(400.0, 0.0, 0.0, 0.0))
            for liquid, _ in cases:
                ctx = alone.context()
                alone.fix(ctx, sensors=sensors, gait_phase=[0, 0.3, 0, 0], joint_targets=targets, buoyancy_force=np.zeros(3 * sk.n_bodies))
                if liquid is not None:
                    alone.fix(ctx, liquid_state=[0.3, *liquid])
                outs[name, liquid] = alone.eval(ctx, "pd_torque")
        for liquid, thick in cases:
            expected = outs["bounded" if thick else "unbounded", liquid]
            np.testing.assert_allclose(outs["thick", liquid], expected, atol=1e-9)
            differs.append(not np.allclose(outs["bounded", liquid], outs["unbounded", liquid], atol=1e-9))
    assert any(differs)  # one of the twists is past b the way the excess turns it


def test_a_negative_shallow_drag_baseline_is_refused():
    with pytest.raises(ConfigError, match=r"shallow_drag_baseline: -1\.0; allowed: 0 to 100000"):
        build_alone(PdTracking(shallow_drag_baseline=-1.0))
