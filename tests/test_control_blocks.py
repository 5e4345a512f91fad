"""Each walking block in isolation, with hand-made contexts (FixValue, Eval, compare)."""

from pathlib import Path

import numpy as np
import pytest

from hydrowalk.control.gait_phase import GaitPhase, GaitPhaseSystem
from hydrowalk.control.gravity_compensator import GravityCompensator, GravityCompensatorSystem
from hydrowalk.control.linear_ipm import LinearIpm, LinearIpmSystem, ipm_step
from hydrowalk.control.pd_tracking import PdTracking, PdTrackingSystem
from hydrowalk.control.pose_targets import PoseTargets, PoseTargetsSystem
from hydrowalk.control.reference import MIRROR, CompiledReference, load_reference
from hydrowalk.control.sensors import SensorLayout, sensors_from_plant
from hydrowalk.control.skeleton import GRAVITY, heading_of, yaw_matrix
from hydrowalk.control.swing_ik import SwingIk, SwingIkSystem, two_link_ik
from hydrowalk.control.torque_limiter import TorqueLimiter, TorqueLimiterSystem, sole_support
from hydrowalk.control.virtual_force import VirtualForce, VirtualForceSystem
from hydrowalk.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def reference():
    return CompiledReference(load_reference(ROOT / "controllers" / "bip_walk_simbicon.yaml"))


def posed(plant, model, pose="walking", mirror=False):
    from hydrowalk.model.poses import POSES, pose_positions

    ctx = plant.CreateDefaultContext()
    q = pose_positions(plant, model, pose)
    if mirror:
        values = POSES[pose](model)
        for joint, v in values.items():
            other = {"l_": "r_", "r_": "l_"}.get(joint[:2], "")
            if other:
                q[model.position_slice(other + joint[2:])] = v
    q[4:7] = [0.0, 0.0, 1.0]
    plant.SetPositions(ctx, q)
    return ctx


def port_names(system):
    ins = [system.get_input_port(i).get_name() for i in range(system.num_input_ports())]
    outs = [system.get_output_port(i).get_name() for i in range(system.num_output_ports())]
    return ins, outs


def step_gait_phase(system, context, t):
    context.SetTime(t)
    xd = system.EvalUniquePeriodicDiscreteUpdate(context)
    context.SetDiscreteState(0, xd.get_vector(0).CopyToVector())
    return system.get_output_port().Eval(context)


def test_gait_phase_swaps_stance_on_a_strike_and_not_before_the_minimum_phase():
    n = 15
    layout = SensorLayout(n)
    system = GaitPhaseSystem(n, GaitPhase(min_phase=0.5, strike_force=20.0), 0.7)
    ctx = system.CreateDefaultContext()
    sensors = np.zeros(layout.size)
    sensors[layout.foot_force] = [600.0, 0.0]
    port = system.GetInputPort("sensors")
    port.FixValue(ctx, sensors)
    out = step_gait_phase(system, ctx, 0.1)
    assert out[0] == 0 and out[2] == 0 and out[3] == 0
    sensors[layout.foot_force] = [300.0, 300.0]  # swing foot loaded early (phi 0.43): no swap
    port.FixValue(ctx, sensors)
    out = step_gait_phase(system, ctx, 0.3)
    assert out[0] == 0 and out[1] == pytest.approx(0.3 / 0.7)
    out = step_gait_phase(system, ctx, 0.4)  # phi 0.57 >= 0.5: strike
    assert out[0] == 1 and out[2] == 1 and out[3] == 1 and out[1] == pytest.approx(0.0)
    out = step_gait_phase(system, ctx, 0.401)
    assert out[0] == 1 and out[3] == 0 and out[1] == pytest.approx(0.001 / 0.7)
    sensors[layout.foot_force] = [0.0, 600.0]
    port.FixValue(ctx, sensors)
    out = step_gait_phase(system, ctx, 0.4 + 1.5 * 0.7 + 0.01)  # time-out
    assert out[0] == 0 and out[2] == 2


def test_pose_targets_are_left_right_mirror_images(bip, reference):
    plant, model, sk = bip
    system = PoseTargetsSystem(plant, model, PoseTargets(), reference)
    L = system.layout
    left = system.evaluate(sensors_from_plant(plant, posed(plant, model), sk), np.array([0.0, 0.4, 0, 0]))
    right = system.evaluate(sensors_from_plant(plant, posed(plant, model, mirror=True), sk), np.array([1.0, 0.4, 0, 0]))
    R_left = sk.q_to_rotations(left[L.q])
    R_right = sk.q_to_rotations(right[L.q])
    for name in sk.joint_names:
        other = {"l_": "r_", "r_": "l_"}.get(name[:2], "") + name[2:] if name[:2] in ("l_", "r_") else name
        np.testing.assert_allclose(R_right[sk.j(other)], MIRROR @ R_left[sk.j(name)] @ MIRROR, atol=1e-9, err_msg=name)
    np.testing.assert_allclose(right[L.root].reshape(3, 3), MIRROR @ left[L.root].reshape(3, 3) @ MIRROR, atol=1e-12)
    assert left[L.active][sk.j("l_hip")] == 0 and right[L.active][sk.j("r_hip")] == 0
    assert np.all(left[L.q] >= sk.lower - 1e-12) and np.all(left[L.q] <= sk.upper + 1e-12)


def test_two_link_ik_reaches_reachable_targets_within_a_millimetre_and_clamps_others(bip):
    plant, model, sk = bip
    ik = SwingIkSystem(plant, model, SwingIk())
    thigh, shank = ik._thigh, ik._shank
    hip = np.array([0.0, -0.1, 0.95])
    rng = np.random.default_rng(0)
    for _ in range(20):
        target = hip + np.array([rng.uniform(-0.3, 0.4), rng.uniform(-0.15, 0.1), -rng.uniform(0.5, 0.85)])
        R, knee = two_link_ik(hip, target, np.array([0.0, 1.0, 0.0]), thigh, shank, 0.3, 0.995)
        c, s = np.cos(knee), np.sin(knee)
        ankle = hip + R @ (thigh + np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]) @ shank)
        assert np.linalg.norm(ankle - target) < 1e-3
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
        assert knee > 0
    far = hip + np.array([0.5, 0.0, -1.5])
    R, knee = two_link_ik(hip, far, np.array([0.0, 1.0, 0.0]), thigh, shank, 0.3, 0.995)
    c, s = np.cos(knee), np.sin(knee)
    ankle = hip + R @ (thigh + np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]) @ shank)
    direction = (far - hip) / np.linalg.norm(far - hip)
    np.testing.assert_allclose((ankle - hip) / np.linalg.norm(ankle - hip), direction, atol=1e-9)
    assert np.linalg.norm(ankle - hip) == pytest.approx(0.995 * (np.linalg.norm(thigh) + np.linalg.norm(shank)))
    # Through the block: a reachable target gives hip/knee coordinates that put the ankle there.
    ctx = posed(plant, model)
    sensors = sensors_from_plant(plant, ctx, sk)
    sv = SensorLayout(sk.n_bodies).unpack(sensors)
    hip_w = sv.p[sk.root_body] + sv.R[sk.root_body] @ sk.pos_in_parent[sk.j("r_hip")]
    target = hip_w + np.array([0.2, -0.02, -0.8])
    out = ik.evaluate(sensors, np.array([0.0, 0.5, 0, 0]), np.concatenate([target, np.zeros(3)]))
    q = plant.GetPositions(ctx).copy()
    q[7:][np.flatnonzero(sk.dof_joint == sk.j("r_hip"))] = out[1:4]
    q[7:][np.flatnonzero(sk.dof_joint == sk.j("r_knee"))] = out[4]
    plant.SetPositions(ctx, q)
    X = plant.EvalBodyPoseInWorld(ctx, model.bodies["r_lower_leg"])
    assert np.linalg.norm(X @ sk.pos_in_parent[sk.j("r_ankle")] - target) < 1e-3


def test_ipm_gives_the_closed_form_for_known_com_states(bip, reference):
    plant, model, sk = bip
    v, h, g = 0.8, 0.95, GRAVITY
    assert ipm_step(np.array([v]), h)[0] == pytest.approx(v * np.sqrt(h / g + v * v / (4 * g * g)))
    system = LinearIpmSystem(plant, model, LinearIpm(alpha=0.05, coronal_limits=[-1, 1], sagittal_limits=[-1, 1]), reference)
    ctx = posed(plant, model)
    layout = SensorLayout(sk.n_bodies)
    sensors = sensors_from_plant(plant, ctx, sk)
    sv = layout.unpack(sensors)
    sv.com_velocity[:] = [0.8, 0.1, 0.0]
    sensors = layout.pack(sv)
    P = system.placement(layout.unpack(sensors), 0, np.array([0.6, 0.0, 0.1]), sv.com, sv.com_velocity)
    h = sv.com[2] - sv.p[sk.b("l_foot")][2]
    d = ipm_step(np.array([0.8, 0.1]), h)
    np.testing.assert_allclose(P[:2] - sv.com[:2], [d[0] - 0.05 * 0.6, d[1] - 0.05], atol=1e-9)
    # At phase 1 the swing-foot target is the placement itself (horizontal fraction 1).
    out = system.evaluate(sensors, np.array([0.0, 1.0, 0, 0]), np.array([0.6, 0.0, 0.1]), np.array([-0.3, -0.1, 0.05]))
    np.testing.assert_allclose(out[:2], P[:2], atol=1e-9)


@pytest.mark.parametrize("stance", [0, 1])
def test_gravity_compensation_of_a_static_pose_equals_the_plants_gravity_torques(bip, stance):
    plant, model, sk = bip
    ctx = posed(plant, model)
    sensors = sensors_from_plant(plant, ctx, sk)
    sv = SensorLayout(sk.n_bodies).unpack(sensors)
    gravity = plant.CalcGravityGeneralizedForces(ctx)[6:]
    # Chains ending at the pelvis ('none'): every joint outside the stance leg carries its subtree.
    system = GravityCompensatorSystem(plant, model, GravityCompensator(stance_chain="none"))
    gen = sk.torque_to_generalized(sv.R, system.joint_torques(sv.R, sv.p, stance))
    leg = sk.subtree[sk.j(("l_hip", "r_hip")[stance])]
    outside = np.array([not leg[sk.child[j]] for j in sk.dof_joint])
    np.testing.assert_allclose(gen[outside], -gravity[outside], atol=1e-9)
    np.testing.assert_allclose(gen[~outside], 0.0, atol=1e-12)
    # 'hip': the stance hip also carries everything it supports: the net moment about it
    # equals the weight moment of all compensated bodies about the hip.
    system = GravityCompensatorSystem(plant, model, GravityCompensator(stance_chain="hip"))
    tau = system.joint_torques(sv.R, sv.p, stance)
    hip = sk.j(("l_hip", "r_hip")[stance])
    pj = sk.joint_positions_world(sv.R, sv.p)
    bodies = ~leg
    bodies[sk.root_body] = False
    F = np.zeros((sk.n_bodies, 3))
    F[:, 2] = sk.masses * GRAVITY
    expected = -np.cross(sv.p[bodies] - pj[hip], F[bodies]).sum(axis=0)
    np.testing.assert_allclose(tau[hip], expected, atol=1e-9)


def test_torque_limits_hold():
    nv = 34
    limits = np.r_[np.zeros(6), np.full(28, 100.0)]
    limits[10] = 200.0
    system = TorqueLimiterSystem(nv, limits, TorqueLimiter(period=0.0))
    ctx = system.CreateDefaultContext()
    rng = np.random.default_rng(0)
    system.GetInputPort("pd_torque").FixValue(ctx, rng.normal(0, 300, nv))
    system.GetInputPort("compensation_torque").FixValue(ctx, rng.normal(0, 300, nv))
    out = system.GetOutputPort("applied_generalized_force").Eval(ctx)
    assert np.all(np.abs(out) <= limits + 1e-12)
    assert np.all(out[:6] == 0)
    sat = system.GetOutputPort("saturation").Eval(ctx)
    assert np.all((np.abs(out[6:]) == limits[6:]) == (sat[6:] > 0.5))
    latched = TorqueLimiterSystem(nv, limits, TorqueLimiter(period=1e-3))
    lctx = latched.CreateDefaultContext()
    latched.GetInputPort("pd_torque").FixValue(lctx, np.full(nv, 1e4))
    xd = latched.EvalUniquePeriodicDiscreteUpdate(lctx)
    lctx.SetDiscreteState(0, xd.get_vector(0).CopyToVector())
    np.testing.assert_array_equal(latched.GetOutputPort("applied_generalized_force").Eval(lctx), limits)


def test_keep_cop_in_sole_bounds_each_loaded_ankle_by_its_predicted_centre_of_pressure(bip):
    plant, model, sk = bip
    config = TorqueLimiter(keep_cop_in_sole=True, cop_margin=0.01, cop_min_load=30.0)
    sole = sole_support(model, config)
    # bip.yaml by hand: heel spheres at x = -0.08, the toes' at 0.05 + 0.025 + 0.03 = 0.105; sides at y = +-0.035.
    np.testing.assert_allclose(sole.lower, [-0.07, -0.025])
    np.testing.assert_allclose(sole.upper, [0.095, 0.025])
    nv = plant.num_velocities()
    system = TorqueLimiterSystem(nv, model.effort_limits(nv), config, sole)
    ctx = system.CreateDefaultContext()
    la, ra = model.velocity_slice("l_ankle").start, model.velocity_slice("r_ankle").start
    previous = np.zeros(2 * nv)
    previous[la], previous[ra + 1] = 5.0, -2.0
    ctx.SetDiscreteState(0, previous)
    layout = SensorLayout(sk.n_bodies)
    sensors = np.zeros(layout.size)
    sensors[layout.foot_force] = [300.0, 300.0]
    sensors[layout.foot_cop] = [0.0, 0.01, 0.02, -0.03]  # left (x, y), right (x, y); the right CoP is off the sole's inner band
    system.GetInputPort("sensors").FixValue(ctx, sensors)
    command = np.zeros(nv)
    command[6:] = 1.0
    command[la], command[la + 1], command[ra], command[ra + 1] = 100.0, -50.0, 10.0, -20.0
    system.GetInputPort("pd_torque").FixValue(ctx, command)

    def latched():
        return system.EvalUniquePeriodicDiscreteUpdate(ctx).get_vector(0).CopyToVector()[:nv]

    out = latched()
    # Left pitch: CoP 0 + (tau - 5) / 300 <= 0.095 -> tau <= 33.5 (toes-down torque moves it forward).
    assert out[la] == pytest.approx(33.5)
    # Left roll (axis +x): the CoP moves from 0.01 by -(tau - 0) / 300; kept in [-0.025, 0.025] -> tau in [-4.5, 10.5].
    assert out[la + 1] == pytest.approx(-4.5)
    # Right pitch: within [300 (-0.07 - 0.02), 300 (0.095 - 0.02)] = [-27, 22.5]: left as commanded.
    assert out[ra] == pytest.approx(10.0)
    # Right roll (axis -x): CoP -0.03 + (tau + 2) / 300 in [-0.025, 0.025] -> tau in [-0.5, 14.5]: the torque is
    # moved back past the last one, which puts the CoP back inside.
    assert out[ra + 1] == pytest.approx(-0.5)
    others = np.ones(nv, bool)
    others[[la, la + 1, ra, ra + 1]] = False
    others[:6] = False
    np.testing.assert_array_equal(out[others], command[others])
    # An unloaded foot (the swing foot) keeps its torque, up to the effort limit.
    sensors[layout.foot_force] = [10.0, 300.0]
    system.GetInputPort("sensors").FixValue(ctx, sensors)
    out = latched()
    assert out[la] == pytest.approx(100.0) and out[la + 1] == pytest.approx(-50.0)
    assert out[ra + 1] == pytest.approx(-0.5)


@pytest.mark.parametrize(
    "config, key",
    [
        (TorqueLimiter(keep_cop_in_sole=True, period=0.0), "period"),
        (TorqueLimiter(keep_cop_in_sole=True, cop_margin=float("nan")), "cop_margin"),
        (TorqueLimiter(keep_cop_in_sole=True, cop_margin=0.04), "cop_margin"),
        (TorqueLimiter(keep_cop_in_sole=True, cop_min_load=-1.0), "cop_min_load"),
    ],
)
def test_keep_cop_in_sole_rejects_settings_it_cannot_use(bip, config, key):
    model = bip[1]
    with pytest.raises(ConfigError, match=f"diagram.yaml: blocks.torque_limiter.{key}"):
        sole_support(model, config, "diagram.yaml: blocks.torque_limiter")


def test_pd_holds_no_torque_at_its_target_and_makes_up_the_root_torque_at_the_hips(bip, reference):
    plant, model, sk = bip
    pd = PdTrackingSystem(plant, model, PdTracking(), reference.ref.gains)
    targets_sys = PoseTargetsSystem(plant, model, PoseTargets(), reference)
    ctx = posed(plant, model)
    sensors = sensors_from_plant(plant, ctx, sk, foot_force=(700.0, 0.0))
    targets = targets_sys.evaluate(sensors, np.array([0.0, 0.3, 0, 0]))
    tau = pd.joint_torques(sensors, np.array([0.0, 0.3, 0, 0]), targets, None)
    sv = SensorLayout(sk.n_bodies).unpack(sensors)
    R_pel = sv.R[sk.root_body]
    # Net torque on the pelvis from its child joints = the root PD torque.
    net = -tau[sk.root_children].sum(axis=0)
    L = targets_sys.layout
    from hydrowalk.control.rotations import rotation_log

    e = rotation_log((targets[L.root].reshape(3, 3) @ R_pel.T)[None])[0]
    g = reference.ref.gains["root"]
    expected = R_pel @ (np.asarray(g.scale) * (R_pel.T @ (g.kp * e)))
    np.testing.assert_allclose(net, expected, atol=1e-9)
    # A pose exactly at its local targets gets no torque on those joints.
    q = plant.GetPositions(ctx).copy()
    q[7:] = targets[L.q]
    plant.SetPositions(ctx, q)
    sensors = sensors_from_plant(plant, ctx, sk, foot_force=(700.0, 0.0))
    tau = pd.joint_torques(sensors, np.array([0.0, 0.3, 0, 0]), targets, None)
    local = [sk.j(n) for n in ("l_knee", "r_knee", "l_elbow", "r_elbow", "l_shoulder", "r_shoulder", "l_toe", "r_toe")]
    np.testing.assert_allclose(tau[local], 0.0, atol=1e-9)


def test_pd_bounds_the_stance_hip_yaw_by_the_sole_friction_it_has(bip, reference):
    """The stance hip's vertical torque: bounded by yaw_grip x load on heel or front, by
    yaw_grip_flat x load on a flat foot only while that foot spins faster than grip_spin_rate,
    otherwise the PD's own make-up torque (what PdTracking without bounds gives)."""
    plant, model, sk = bip
    layout = SensorLayout(sk.n_bodies)
    # A heading target 0.5 rad off the pelvis's: the root make-up asks the stance hip for a large twist.
    targets_sys = PoseTargetsSystem(plant, model, PoseTargets(heading=0.5), reference)
    phase = np.array([0.0, 0.3, 0, 0])
    load = 600.0
    cfg = PdTracking(yaw_grip=0.02, yaw_grip_flat=0.06, grip_spin_rate=0.5)
    free = PdTrackingSystem(plant, model, PdTracking(yaw_grip=0.0, yaw_grip_flat=0.0), reference.ref.gains)
    pd = PdTrackingSystem(plant, model, cfg, reference.ref.gains)
    hip, foot = sk.j("l_hip"), sk.body_index["l_foot"]

    def twist(system, heel_toe, spin):
        sv = layout.unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(load, 0.0), heel_toe_force=heel_toe))
        sv.w[foot, 2] = spin
        sensors = layout.pack(sv)
        return system.joint_torques(sensors, phase, targets_sys.evaluate(sensors, phase), None)[hip, 2]

    flat, on_front = (300.0, 300.0, 0.0, 0.0), (20.0, 580.0, 0.0, 0.0)
    demand = np.sign(twist(free, flat, 0.0))
    for spin in (0.0, 0.3 * demand, 2.0 * demand, -2.0 * demand):
        for heel_toe in (flat, on_front):
            unbounded = twist(free, heel_toe, spin)
            assert abs(unbounded) > 0.06 * load  # the demand exceeds every bound below
            if heel_toe is on_front:
                expected = 0.02 * load
            else:  # bounded only while the foot spins faster than 0.5 rad/s, either way
                expected = 0.06 * load if abs(spin) > 0.5 else abs(unbounded)
            assert twist(pd, heel_toe, spin) == pytest.approx(np.sign(unbounded) * expected, rel=1e-12)


def test_pd_moves_the_yaw_the_sole_cannot_hold_to_the_swing_hip(bip, reference):
    """yaw_excess_to_swing_hip: the stance hip keeps the bounded yaw torque, the swing hip adds what
    the bound took away, so the hips' total vertical torque on the pelvis is the unbounded PD's;
    every other torque is the bounded PD's."""
    plant, model, sk = bip
    targets_sys = PoseTargetsSystem(plant, model, PoseTargets(heading=0.5), reference)
    free = PdTrackingSystem(plant, model, PdTracking(yaw_grip=0.0, yaw_grip_flat=0.0), reference.ref.gains)
    bounded = PdTrackingSystem(plant, model, PdTracking(), reference.ref.gains)
    moved = PdTrackingSystem(plant, model, PdTracking(yaw_excess_to_swing_hip=True), reference.ref.gains)
    load = 400.0
    for stance in (0, 1):
        phase = np.array([float(stance), 0.3, 0, 0])
        hip, swing_hip = sk.j(("l_hip", "r_hip")[stance]), sk.j(("r_hip", "l_hip")[stance])
        forces = (load, 0.0) if stance == 0 else (0.0, load)
        on_heel = (load, 0.0, 0.0, 0.0) if stance == 0 else (0.0, 0.0, load, 0.0)
        sensors = sensors_from_plant(plant, posed(plant, model), sk, foot_force=forces, heel_toe_force=on_heel)
        targets = targets_sys.evaluate(sensors, phase)
        t_free, t_bounded, t_moved = (s.joint_torques(sensors, phase, targets, None) for s in (free, bounded, moved))
        assert abs(t_free[hip, 2]) > 0.02 * load + 1.0  # the demand exceeds the heel's bound
        assert t_moved[hip, 2] == pytest.approx(np.sign(t_free[hip, 2]) * 0.02 * load, rel=1e-12)
        assert t_moved[hip, 2] + t_moved[swing_hip, 2] == pytest.approx(t_free[hip, 2] + t_free[swing_hip, 2], rel=1e-12)
        t_moved[swing_hip, 2] = t_bounded[swing_hip, 2]
        np.testing.assert_allclose(t_moved, t_bounded, atol=1e-9)


def test_pd_damps_the_stance_foot_spin_at_the_stance_hip_only(bip, reference):
    """stance_foot_yaw_damping k adds -k x (stance foot's vertical angular velocity) to the stance
    hip's vertical torque, after the grip bound, for either stance; no other torque changes, and a
    still foot (or the swing foot spinning) gets nothing."""
    plant, model, sk = bip
    layout = SensorLayout(sk.n_bodies)
    targets_sys = PoseTargetsSystem(plant, model, PoseTargets(heading=0.5), reference)
    k = 20.0
    plain = PdTrackingSystem(plant, model, PdTracking(), reference.ref.gains)
    damped = PdTrackingSystem(plant, model, PdTracking(stance_foot_yaw_damping=k), reference.ref.gains)
    for stance in (0, 1):
        phase = np.array([float(stance), 0.3, 0, 0])
        hip = sk.j(("l_hip", "r_hip")[stance])
        foot, other = (sk.body_index[f] for f in (("l_foot", "r_foot")[stance], ("r_foot", "l_foot")[stance]))
        for spin_foot, spin, expected in ((foot, 3.0, -3.0 * k), (foot, -1.5, 1.5 * k), (foot, 0.0, 0.0), (other, 3.0, 0.0)):
            forces = (500.0, 0.0) if stance == 0 else (0.0, 500.0)
            sv = layout.unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=forces))
            sv.w[spin_foot, 2] = spin
            sensors = layout.pack(sv)
            targets = targets_sys.evaluate(sensors, phase)
            diff = damped.joint_torques(sensors, phase, targets, None) - plain.joint_torques(sensors, phase, targets, None)
            assert diff[hip, 2] == pytest.approx(expected, abs=1e-9)
            diff[hip, 2] = 0.0
            np.testing.assert_allclose(diff, 0.0, atol=1e-9)


def test_pd_scales_only_the_stance_knee_by_the_weight_share_buoyancy_leaves(bip, reference):
    """Stance knee torque x (1 - B / (M g))^p, every other joint as on dry ground; 1 without the input."""
    plant, model, sk = bip
    targets_sys = PoseTargetsSystem(plant, model, PoseTargets(), reference)
    ctx = posed(plant, model)
    sensors = sensors_from_plant(plant, ctx, sk, foot_force=(700.0, 0.0))
    weight = sk.total_mass * 9.81
    buoyancy = np.zeros((sk.n_bodies, 3))
    buoyancy[sk.b("l_upper_leg"), 2] = 0.15 * weight  # 25 % of the weight carried, on two bodies
    buoyancy[sk.b("pelvis"), 2] = 0.10 * weight
    buoyancy[sk.b("pelvis"), 0] = 50.0  # horizontal parts do not count
    for stance in (0, 1):
        phase = np.array([float(stance), 0.3, 0, 0])
        targets = targets_sys.evaluate(sensors, phase)
        knee, other_knee = sk.j(("l_knee", "r_knee")[stance]), sk.j(("r_knee", "l_knee")[stance])
        dry = PdTrackingSystem(plant, model, PdTracking(), reference.ref.gains).joint_torques(sensors, phase, targets, None)
        assert np.linalg.norm(dry[knee]) > 1.0  # the pose is off the knee's target: there is a torque to scale
        for p, gain in ((1.0, 0.75), (2.0, 0.5625), (0.0, 1.0)):
            pd = PdTrackingSystem(plant, model, PdTracking(stance_knee_weight_exponent=p), reference.ref.gains)
            assert pd.stance_knee_gain(buoyancy.ravel()) == pytest.approx(gain, rel=1e-12)
            wet = pd.joint_torques(sensors, phase, targets, None, buoyancy.ravel())
            np.testing.assert_allclose(wet[knee], gain * dry[knee], rtol=1e-12, atol=1e-12)
            rest = [j for j in range(sk.n_joints) if j != knee]
            np.testing.assert_array_equal(wet[rest], dry[rest])
            assert np.linalg.norm(wet[other_knee]) == np.linalg.norm(dry[other_knee])
    assert PdTrackingSystem(plant, model, PdTracking(), reference.ref.gains).stance_knee_gain(buoyancy.ravel()) == 1.0  # off by default
    pd = PdTrackingSystem(plant, model, PdTracking(stance_knee_weight_exponent=1.0), reference.ref.gains)
    assert pd.stance_knee_gain(None) == 1.0 and pd.stance_knee_gain(np.zeros(3 * sk.n_bodies)) == 1.0
    floating = np.zeros((sk.n_bodies, 3))
    floating[sk.b("torso"), 2] = 1.5 * weight
    assert pd.stance_knee_gain(floating.ravel()) == 0.0  # more lift than weight: the share is clamped at 0
    # With a full-weight share of 0.8 the knee keeps its gain while w >= 0.8, and (w / 0.8)^p below.
    shallow = PdTrackingSystem(
        plant, model, PdTracking(stance_knee_weight_exponent=2.0, stance_knee_full_weight_share=0.8), reference.ref.gains
    )
    assert shallow.stance_knee_gain(buoyancy.ravel()) == pytest.approx((0.75 / 0.8) ** 2, rel=1e-12)
    assert shallow.stance_knee_gain((0.4 * buoyancy).ravel()) == 1.0  # w = 0.9
    assert shallow.stance_knee_gain((0.8 * buoyancy).ravel()) == pytest.approx(1.0, rel=1e-12)  # w = 0.8 exactly
    context = pd.CreateDefaultContext()
    for name, value in (
        ("sensors", sensors),
        ("gait_phase", np.array([0.0, 0.3, 0, 0])),
        ("joint_targets", targets_sys.evaluate(sensors, np.array([0.0, 0.3, 0, 0]))),
    ):
        pd.GetInputPort(name).FixValue(context, value)
    dry_port = pd.GetOutputPort("pd_torque").Eval(context).copy()
    pd.GetInputPort("buoyancy_force").FixValue(context, buoyancy.ravel())
    wet_port = pd.GetOutputPort("pd_torque").Eval(context)
    changed = np.flatnonzero(wet_port != dry_port)
    assert set(changed) <= set(range(*model.velocity_slice("l_knee").indices(plant.num_velocities()))) and changed.size > 0


def test_virtual_force_is_bounded_and_pushes_towards_the_target_speed(bip):
    plant, model, sk = bip
    vf = VirtualForceSystem(plant, model, VirtualForce())
    ctx = posed(plant, model)
    layout = SensorLayout(sk.n_bodies)
    sensors = sensors_from_plant(plant, ctx, sk, foot_force=(700.0, 0.0))
    sv = layout.unpack(sensors)
    F = vf.force(sv, 0, np.array([0.6, 0.0, 0.1]))
    assert 0 < F[0] <= 60.0 and abs(F[1]) <= 100.0
    sv.com_velocity[0] = 1.0
    F = vf.force(sv, 0, np.array([0.6, 0.0, 0.1]))
    assert F[0] == pytest.approx(-60.0)
    tau = vf.joint_torques(sv, np.array([0.0, 0.5, 0, 0]), np.array([0.6, 0.0, 0.1]))
    assert np.all(tau[[sk.j("r_hip"), sk.j("r_knee"), sk.j("r_ankle")]] == 0)


def test_virtual_force_coronal_position_term_aims_half_a_step_width_towards_the_swing_side(bip):
    """a_cor = kd (d_des - d) + kv (V_d - v): zero force with the COM at d_des, mirrored per stance."""
    plant, model, sk = bip
    kd, share, width = 20.0, 1.0, 0.14
    vf = VirtualForceSystem(plant, model, VirtualForce(kd_coronal=kd, kv_coronal=0.0, coronal_com_offset=share, max_coronal=1e6))
    ctx = posed(plant, model)
    sv = SensorLayout(sk.n_bodies).unpack(sensors_from_plant(plant, ctx, sk, foot_force=(700.0, 700.0)))
    Rh = yaw_matrix(heading_of(sv.R[sk.root_body]))
    target = np.array([0.0, 0.0, width])
    sv.com_velocity[:] = 0.0
    for stance, foot, toward_swing in ((0, "l_foot", -1.0), (1, "r_foot", 1.0)):
        d_des = toward_swing * share * width / 2
        for d in (d_des, d_des + 0.03, d_des - 0.05):
            sv.com[:] = sv.p[sk.b(foot)] + Rh @ np.array([0.0, d, 0.0])
            F = Rh.T @ vf.force(sv, stance, target)
            assert F[1] == pytest.approx(kd * (d_des - d) * sk.total_mass, abs=1e-9)
    plain = VirtualForceSystem(plant, model, VirtualForce(kd_coronal=kd, kv_coronal=0.0, coronal_com_offset=0.0, max_coronal=1e6))
    sv.com[:] = sv.p[sk.b("l_foot")] + Rh @ np.array([0.0, -0.07, 0.0])
    assert (Rh.T @ plain.force(sv, 0, target))[1] == pytest.approx(kd * 0.07 * sk.total_mass)  # 0: over the stance foot


def test_virtual_force_step_integral_moves_the_offset_by_the_step_mean_error(bip):
    """offset += k (mean V_d - mean V) over the step's ticks at each step end, per axis, bounded;
    sums restart; a step during which the start block held the walk is not learned from."""
    plant, model, sk = bip
    cfg = VirtualForce(step_integral_sagittal=0.5, step_integral_coronal=0.2, max_offset_sagittal=0.3, max_offset_coronal=0.25)
    vf = VirtualForceSystem(plant, model, cfg)
    ctx = posed(plant, model)
    sv = SensorLayout(sk.n_bodies).unpack(sensors_from_plant(plant, ctx, sk, foot_force=(700.0, 0.0)))
    Rh = yaw_matrix(heading_of(sv.R[sk.root_body]))
    speeds = [0.50, 0.52, 0.54, 0.56]
    targets = [0.50, 0.55, 0.60, 0.65]  # a ramp: the step's mean target, not its last value, is what it walked against

    def one_step(x: np.ndarray, starting: tuple[bool, ...] = (False,) * 4) -> np.ndarray:
        for i, (s, tg, st) in enumerate(zip(speeds, targets, starting, strict=True)):
            sv.com_velocity[:] = Rh @ np.array([s, -0.02, 0.0])
            x = vf.step_update(x, sv, np.array([tg, 0.05, 0.1]), step_event=False, starting=st)
            assert x[6] == i + 1
        sv.com_velocity[:] = Rh @ np.array([0.7, 0.0, 0.0])
        return vf.step_update(x, sv, np.array([0.9, 0.0, 0.1]), step_event=True)

    x = one_step(np.zeros(8), starting=(True, True, False, False))  # the weight shift from standing: not learned from
    np.testing.assert_array_equal(x[:2], [0.0, 0.0])
    np.testing.assert_allclose(x[2:], [0.7, 0.0, 0.9, 0.0, 1.0, 0.0], atol=1e-12)  # the flag clears with the new step
    x[2:7] = 0.0
    x = one_step(x)
    np.testing.assert_allclose(x[:2], [0.5 * (np.mean(targets) - np.mean(speeds)), 0.2 * (0.05 + 0.02)], atol=1e-12)
    np.testing.assert_allclose(x[2:], [0.7, 0.0, 0.9, 0.0, 1.0, 0.0], atol=1e-12)  # the new step starts with this tick
    x = vf.step_update(x, sv, np.array([5.0, -5.0, 0.1]), step_event=False)
    x = vf.step_update(x, sv, np.array([5.0, -5.0, 0.1]), step_event=True)
    assert x[0] == pytest.approx(0.3) and x[1] == pytest.approx(-0.25)  # bounded per axis
    # Through the Drake port: a fixed start_weight > 0 sets the flag on the tick's update.
    context = vf.CreateDefaultContext()
    vf.GetInputPort("sensors").FixValue(context, SensorLayout(sk.n_bodies).pack(sv))
    vf.GetInputPort("gait_phase").FixValue(context, np.array([0.0, 0.3, 0.0, 0.0]))
    vf.GetInputPort("target").FixValue(context, np.array([0.6, 0.0, 0.1]))
    vf.GetInputPort("start_weight").FixValue(context, np.array([0.4]))
    state = vf.EvalUniquePeriodicDiscreteUpdate(context).get_vector().CopyToVector()
    assert state[6] == 1.0 and state[7] == 1.0


def test_port_names_are_spelled_as_documented(bip, reference):
    plant, model, _ = bip
    cases = [
        (GaitPhaseSystem(15, GaitPhase(), 0.7), ["sensors", "start_weight"], ["gait_phase"]),
        (PoseTargetsSystem(plant, model, PoseTargets(), reference), ["sensors", "gait_phase", "reference_angles"], ["joint_targets"]),
        (
            PdTrackingSystem(plant, model, PdTracking(), reference.ref.gains),
            ["sensors", "gait_phase", "joint_targets", "swing_leg_targets", "buoyancy_force"],
            ["pd_torque"],
        ),
        (
            LinearIpmSystem(plant, model, LinearIpm(), reference),
            ["sensors", "gait_phase", "target", "swing_foot_reference"],
            ["swing_foot_target"],
        ),
        (SwingIkSystem(plant, model, SwingIk()), ["sensors", "gait_phase", "swing_foot_target"], ["swing_leg_targets"]),
        (GravityCompensatorSystem(plant, model, GravityCompensator()), ["sensors", "gait_phase"], ["compensation_torque"]),
        (
            VirtualForceSystem(plant, model, VirtualForce()),
            ["sensors", "gait_phase", "target", "start_weight"],
            ["velocity_torque", "virtual_force", "speed_offset"],
        ),
        (
            TorqueLimiterSystem(34, np.zeros(34), TorqueLimiter()),
            ["pd_torque", "compensation_torque", "velocity_torque", "start_torque", "start_weight"],
            ["applied_generalized_force", "saturation"],
        ),
    ]
    for system, ins, outs in cases:
        assert port_names(system) == (ins, outs), type(system).__name__
        doc = type(system).__doc__
        for name in ins + outs:
            assert f"- {name}" in doc, (type(system).__name__, name)
        for name in getattr(system, "optional_inputs", ()):
            assert f"- {name} (optional)" in doc, (type(system).__name__, name)


def pd_torques(systems: dict, **inputs) -> dict:
    """Each !PdTracking system's pd_torque with ``inputs`` (port name -> value) fixed."""
    out = {}
    for name, system in systems.items():
        context = system.CreateDefaultContext()
        for port, value in inputs.items():
            system.GetInputPort(port).FixValue(context, value)
        out[name] = system.GetOutputPort("pd_torque").Eval(context).copy()
    return out



def test_pd_gives_no_yaw_excess_to_a_swing_hip_twisted_past_the_bound(bip, reference):
    """swing_twist_excess_bound b: the pd_torque output (FixValue -> Eval) is the moved excess's
    (yaw_excess_to_swing_hip alone) while the swing hip's twist coordinate, set in the plant, is
    within +-b or the excess turns it back towards 0; it is the bounded PD's (no excess) when
    |twist| >= b and the excess twists it further."""
    plant, model, sk = bip
    b = 0.8
    systems = {
        name: PdTrackingSystem(plant, model, cfg, reference.ref.gains)
        for name, cfg in (
            ("bounded", PdTracking()),
            ("moved", PdTracking(yaw_excess_to_swing_hip=True)),
            ("within", PdTracking(yaw_excess_to_swing_hip=True, swing_twist_excess_bound=b)),
        )
    }
    load = 400.0
    seen = set()
    for stance in (0, 1):
        swing_name = ("r_hip", "l_hip")[stance]
        twist_v = model.velocity_slice(swing_name).start + 2
        phase = np.array([float(stance), 0.3, 0, 0])
        forces = (load, 0.0) if stance == 0 else (0.0, load)
        on_heel = (load, 0.0, 0.0, 0.0) if stance == 0 else (0.0, 0.0, load, 0.0)
        for heading in (0.5, -0.5):
            targets_sys = PoseTargetsSystem(plant, model, PoseTargets(heading=heading), reference)
            for twist in (-b - 0.3, -b + 0.1, 0.2, b - 0.1, b + 0.3):
                ctx = posed(plant, model)
                q = plant.GetPositions(ctx)
                q[model.position_slice(swing_name).start + 2] = twist
                plant.SetPositions(ctx, q)
                sensors = sensors_from_plant(plant, ctx, sk, foot_force=forces, heel_toe_force=on_heel)
                targets = targets_sys.evaluate(sensors, phase)
                out = pd_torques(systems, sensors=sensors, gait_phase=phase, joint_targets=targets)
                # The heading error asks the heel for more twist than it holds: there is an excess to move.
                assert not np.allclose(out["moved"], out["bounded"], atol=1e-9)
                # The excess's sign on the swing hip's twist coordinate, from the two other PDs.
                excess = out["moved"][twist_v] - out["bounded"][twist_v]
                blocked = abs(twist) >= b and excess * twist > 0
                seen.add(blocked)
                np.testing.assert_allclose(out["within"], out["bounded" if blocked else "moved"], atol=1e-9)
    assert seen == {True, False}


def test_pd_takes_the_shallow_twist_bound_where_buoyancy_leaves_the_weight_on_the_legs(bip, reference):
    """shallow_swing_twist_excess_bound b_s with shallow_weight_share w_s: with a buoyancy_force input
    that leaves w = 1 - B / (M g) >= w_s of the weight, pd_torque is the one of swing_twist_excess_bound
    b_s; below w_s it is the one of swing_twist_excess_bound (here inf: the excess always moved)."""
    plant, model, sk = bip
    b = 0.8
    weight = float(np.sum(sk.masses)) * GRAVITY
    systems = {
        name: PdTrackingSystem(plant, model, cfg, reference.ref.gains)
        for name, cfg in (
            ("moved", PdTracking(yaw_excess_to_swing_hip=True)),
            ("within", PdTracking(yaw_excess_to_swing_hip=True, swing_twist_excess_bound=b)),
            ("shallow", PdTracking(yaw_excess_to_swing_hip=True, shallow_swing_twist_excess_bound=b, shallow_weight_share=0.7)),
        )
    }
    stance, swing_name, load = 0, "r_hip", 400.0
    phase = np.array([float(stance), 0.3, 0, 0])
    targets_sys = PoseTargetsSystem(plant, model, PoseTargets(heading=0.5), reference)
    differs = []
    for twist in (-b - 0.3, 0.2, b + 0.3):
        ctx = posed(plant, model)
        q = plant.GetPositions(ctx)
        q[model.position_slice(swing_name).start + 2] = twist
        plant.SetPositions(ctx, q)
        sensors = sensors_from_plant(plant, ctx, sk, foot_force=(load, 0.0), heel_toe_force=(load, 0.0, 0.0, 0.0))
        targets = targets_sys.evaluate(sensors, phase)
        for lift_share, expected in ((0.0, "within"), (0.3, "within"), (0.31, "moved"), (0.6, "moved")):
            buoyancy = np.zeros(3 * sk.n_bodies)
            buoyancy[2] = lift_share * weight  # all on one body: only the sum counts
            out = pd_torques(systems, sensors=sensors, gait_phase=phase, joint_targets=targets, buoyancy_force=buoyancy)
            np.testing.assert_allclose(out["shallow"], out[expected], atol=1e-9)
            differs.append(not np.allclose(out["within"], out["moved"], atol=1e-9))
    assert any(differs)  # some twist is past the bound the way the excess would turn it
