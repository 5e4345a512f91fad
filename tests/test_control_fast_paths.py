"""The controller's compiled kernels against simple independent references, on random inputs.

Each fast path (numba kernels in rotations, skeleton, reference, the blocks) is compared
with a plain implementation: Drake's own rotation conversions, the batched numpy
versions kept next to the kernels, or a copy of the block's earlier numpy code written
out here. Agreement is to rounding (1e-10 or better), so a speed-up cannot silently
change the math.
"""

from pathlib import Path

import numpy as np
import pytest
from pydrake.math import RollPitchYaw, RotationMatrix

from hydrowalk.control.force_field_compensator import ForceFieldCompensator, ForceFieldCompensatorSystem
from hydrowalk.control.immersed_ipm import ImmersedIpm, ImmersedIpmSystem
from hydrowalk.control.learned_velocity_tuner import LearnedVelocityTuner, LearnedVelocityTunerSystem, catmull_rom_uniform
from hydrowalk.control.linear_ipm import ipm_step
from hydrowalk.control.pd_tracking import PdTracking, PdTrackingSystem
from hydrowalk.control.pose_targets import PoseTargets, PoseTargetsSystem, stance_frame
from hydrowalk.control.reference import ROLES, CompiledReference, KnotTable, ReferenceStack, load_reference, mirror_rotations
from hydrowalk.control.rotations import (
    axis_angle_to_matrix3,
    matmul3,
    matmul3_nt,
    matmul3_tn,
    matrix_to_rpy,
    matrix_to_rpy3,
    rotation_log,
    rotation_log3,
    rpy_to_matrix,
    rpy_to_matrix3,
)
from hydrowalk.control.sensors import SensorLayout, SensorView, pack_sensors, sensors_from_plant
from hydrowalk.control.skeleton import axis_angle_to_matrix, cross, heading_of, yaw_matrix
from hydrowalk.control.swing_ik import SwingIk, SwingIkSystem, two_link_ik

ROOT = Path(__file__).resolve().parents[1]
TOL = 1e-10


@pytest.fixture(scope="module")
def reference():
    return CompiledReference(load_reference(ROOT / "controllers" / "bip_walk_simbicon.yaml"))


def random_rotations(rng, n: int) -> np.ndarray:
    return rpy_to_matrix(rng.uniform([-np.pi, -1.5, -np.pi], [np.pi, 1.5, np.pi], size=(n, 3)))


def random_sensors(plant, model, sk, rng) -> np.ndarray:
    """A sensors vector of the walking pose with random joint angles and velocities and random foot forces."""
    from hydrowalk.model.poses import pose_positions

    ctx = plant.CreateDefaultContext()
    q = pose_positions(plant, model, "walking")
    q[4:7] = [0.1, -0.05, 1.0]
    q[7:] += rng.normal(0.0, 0.15, q.size - 7)
    plant.SetPositions(ctx, q)
    plant.SetVelocities(ctx, rng.normal(0.0, 0.8, plant.num_velocities()))
    foot = rng.uniform(0.0, 600.0, 2)
    heel_toe = np.array([rng.uniform(0, foot[0]), rng.uniform(0, foot[0]), rng.uniform(0, foot[1]), rng.uniform(0, foot[1])])
    return sensors_from_plant(plant, ctx, sk, foot_force=foot, heel_toe_force=heel_toe)


# --- rotations --------------------------------------------------------------------------


def test_rotation_kernels_match_drake_and_the_batched_numpy_functions():
    rng = np.random.default_rng(1)
    R = random_rotations(rng, 200)
    out, v, M = np.empty((3, 3)), np.empty(3), np.empty((3, 3))
    logs = rotation_log(R)
    for i in range(len(R)):
        rpy = RollPitchYaw(RotationMatrix(R[i])).vector()
        matrix_to_rpy3(R[i], v)
        np.testing.assert_allclose(v, rpy, atol=TOL)
        rpy_to_matrix3(*rpy, out)
        np.testing.assert_allclose(out, RotationMatrix(RollPitchYaw(rpy)).matrix(), atol=TOL)
        rotation_log3(R[i], v)
        aa = RotationMatrix(R[i]).ToAngleAxis()
        np.testing.assert_allclose(v, logs[i], atol=TOL)
        np.testing.assert_allclose(v, aa.axis() * aa.angle(), atol=1e-8)
        axis_angle_to_matrix3(*logs[i], out)
        np.testing.assert_allclose(out, axis_angle_to_matrix(logs[i][None])[0], atol=TOL)
        matmul3(R[i], R[i - 1], M)
        np.testing.assert_allclose(M, R[i] @ R[i - 1], atol=TOL)
        matmul3_tn(R[i], R[i - 1], M)
        np.testing.assert_allclose(M, R[i].T @ R[i - 1], atol=TOL)
        matmul3_nt(R[i], R[i - 1], M)
        np.testing.assert_allclose(M, R[i] @ R[i - 1].T, atol=TOL)
    np.testing.assert_allclose(np.array([matrix_to_rpy3(r, v) or v.copy() for r in R]), matrix_to_rpy(R), atol=TOL)


@pytest.mark.parametrize("angle", [0.0, 1e-9, 1e-4, np.pi - 1e-7, np.pi])
def test_rotation_log_kernel_near_zero_and_pi(angle):
    rng = np.random.default_rng(2)
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    R = axis_angle_to_matrix((axis * angle)[None])
    v = np.empty(3)
    rotation_log3(R[0], v)
    np.testing.assert_allclose(v, rotation_log(R)[0], atol=TOL)
    # Near pi the axis comes from the symmetric part, good to ~sqrt(eps) (in both versions).
    np.testing.assert_allclose(axis_angle_to_matrix(v[None])[0], R[0], atol=1e-6)


# --- skeleton ---------------------------------------------------------------------------


def test_skeleton_kernels_match_the_numpy_versions(bip):
    _, _, sk = bip
    rng = np.random.default_rng(3)
    for _ in range(20):
        q = rng.uniform(-1.2, 1.2, sk.n_dofs)
        np.testing.assert_allclose(sk.q_to_rotations(q), sk.q_to_rotations_numpy(q), atol=TOL)
        R_rel = random_rotations(rng, sk.n_joints)
        np.testing.assert_allclose(sk.rotations_to_q(R_rel), sk.rotations_to_q_numpy(R_rel), atol=TOL)
        R, p, tau = random_rotations(rng, sk.n_bodies), rng.normal(size=(sk.n_bodies, 3)), rng.normal(size=(sk.n_joints, 3))
        axes = np.einsum("kab,kb->ka", R[sk.dof_body], sk.dof_axis)
        np.testing.assert_allclose(sk.torque_to_generalized(R, tau), np.einsum("ka,ka->k", axes, tau[sk.dof_joint]), atol=TOL)
        expected = p[sk.parent] + np.einsum("jab,jb->ja", R[sk.parent], sk.pos_in_parent)
        np.testing.assert_allclose(sk.joint_positions_world(R, p), expected, atol=TOL)


def test_pack_sensors_matches_the_layout(bip):
    _, _, sk = bip
    rng = np.random.default_rng(4)
    n = sk.n_bodies
    R, p, C = random_rotations(rng, n), rng.normal(size=(n, 3)), rng.normal(size=(n, 6))
    masses = sk.masses / sk.total_mass
    forces = np.r_[rng.uniform(0, 500, 6), rng.uniform(-0.05, 0.05, 4)]
    out = np.empty(SensorLayout(n).size)
    pack_sensors(np.concatenate([R, p[:, :, None]], axis=2), C, masses, forces, out)
    view = SensorView(R, p, C[:, :3], C[:, 3:], masses @ p, masses @ C[:, 3:], forces[:2], forces[2:6], forces[6:])
    np.testing.assert_allclose(out, SensorLayout(n).pack(view), atol=TOL)


# --- references -------------------------------------------------------------------------


def test_scalar_spline_kernels_match_the_vectorized_tables():
    rng = np.random.default_rng(5)
    curves = []
    for m in (1, 2, 3, 5, 8):
        x = np.sort(rng.uniform(0, 1, m))
        curves.append(np.column_stack([x + np.arange(m) * 1e-3, rng.normal(size=m)]))
    table = KnotTable(curves)
    for t in np.concatenate([rng.uniform(-0.2, 1.2, 50), [c[0, 0] for c in curves], [c[-1, 0] for c in curves]]):
        np.testing.assert_allclose(table.catmull_rom(float(t)), table.catmull_rom(np.full(len(curves), t)), atol=TOL)
        np.testing.assert_allclose(table.linear(float(t)), table.linear(np.full(len(curves), t)), atol=TOL)


def compose_numpy(ref: CompiledReference, angles: np.ndarray) -> np.ndarray:
    Rc = np.concatenate([axis_angle_to_matrix(ref.axes * angles[:, None]), np.eye(3)[None]], axis=0)
    R = np.broadcast_to(np.eye(3), (len(ROLES), 3, 3)).copy()
    for k in range(ref.comp_slot.shape[1]):
        R = Rc[ref.comp_slot[:, k]] @ R
    return R


def test_blended_references_match_the_weighted_sum_of_each(reference):
    rng = np.random.default_rng(6)
    refs = [reference]
    for _ in range(3):  # the same structure with perturbed knot values and feedback limits
        r = CompiledReference(reference.ref)
        r.knots = KnotTable(
            [
                np.column_stack([r.knots.x[i, : r.knots.count[i]], r.knots.y[i, : r.knots.count[i]] + rng.normal(0, 0.1, r.knots.count[i])])
                for i in range(r.n_components)
            ]
        )
        r.fb_lim = r.fb_lim * rng.uniform(0.01, 1.0, r.fb_lim.shape)
        refs.append(r)
    stack = ReferenceStack(refs)
    for _ in range(30):
        w = rng.uniform(0, 1, len(refs)) * (rng.uniform(size=len(refs)) > 0.3)
        phi, d, v = rng.uniform(0, 1), rng.normal(0, 0.2, 2), rng.normal(0, 0.8, 2)
        expected = sum(w[k] * refs[k].component_angles_numpy(phi, d, v) for k in range(len(refs)) if w[k] > 0)
        np.testing.assert_allclose(stack.blend_angles(w, phi, d, v), expected + np.zeros(reference.n_components), atol=TOL)
        phi1 = min(phi + 0.01, 1.0)
        swing = [
            np.array([r.swing_height.catmull_rom(np.array(t))[0], r.swing_horizontal.catmull_rom(np.array(t))[0]])
            for r in refs
            for t in (phi, phi1)
        ]
        expected = sum(w[k] * np.concatenate([swing[2 * k], swing[2 * k + 1]]) for k in range(len(refs)))
        np.testing.assert_allclose(stack.blend_swing(w, phi, phi1), expected, atol=TOL)
        angles = reference.component_angles(phi, d, v)
        np.testing.assert_allclose(angles, reference.component_angles_numpy(phi, d, v), atol=TOL)
        np.testing.assert_allclose(reference.compose(angles), compose_numpy(reference, angles), atol=TOL)


# --- blocks: their earlier numpy code as the reference ------------------------------------


def pose_targets_numpy(system: PoseTargetsSystem, sensors, gait_phase, angles) -> np.ndarray:
    sk, ref, L = system.skeleton, system.reference, system.layout
    sv = SensorLayout(sk.n_bodies).unpack(sensors)
    stance = round(gait_phase[0])
    phi = min(max(gait_phase[1], 0.0), 1.0)
    Rh, d, v, _ = stance_frame(sv, sk, stance)
    R_roles = compose_numpy(ref, ref.component_angles_numpy(phi, d[:2], v[:2]) if angles is None else angles)
    strength_roles = ref.strength.catmull_rom(np.array(phi))
    if stance == 1:
        R_roles = mirror_rotations(R_roles)
    roles = np.arange(1, len(ROLES))
    joints = system._role_joint[stance]
    R_target = np.empty((sk.n_joints, 3, 3))
    R_target[joints] = R_roles[roles]
    character = np.zeros(sk.n_joints)
    character[joints] = ref.frame[roles]
    strength = np.ones(sk.n_joints)
    strength[joints] = strength_roles[roles]
    R_char_rel = np.transpose(sv.R[sk.parent], (0, 2, 1)) @ (Rh[None] @ R_target)
    R_rel = np.where(character[:, None, None] > 0.5, R_char_rel, R_target)
    active = np.ones(sk.n_joints)
    active[system._stance_hip[stance]] = 0.0
    out = np.zeros(L.size)
    out[L.q] = sk.clamp_q(sk.rotations_to_q_numpy(R_rel))
    out[L.character], out[L.strength], out[L.active] = character, strength, active
    out[L.root] = (yaw_matrix(system._heading) @ R_roles[0]).ravel()
    return out


def pd_torques_numpy(pd: PdTrackingSystem, sensors, gait_phase, targets, swing) -> np.ndarray:
    sk, L, cfg = pd.skeleton, pd._tl, pd._cfg
    sv = SensorLayout(sk.n_bodies).unpack(sensors)
    stance = round(gait_phase[0])
    q_d, v_d, character = targets[L.q].copy(), targets[L.v].copy(), targets[L.character].copy()
    if swing is not None and swing[0] > 0.5:
        hip, knee = pd._hip_dofs[1 - stance], pd._knee_dofs[1 - stance]
        q_d[hip], q_d[knee] = swing[1:4], swing[4]
        v_d[hip], v_d[knee] = swing[5:8], swing[8]
        character[pd._hips[1 - stance]] = character[pd._knees[1 - stance]] = 0.0
    R, w = sv.R, sv.w
    R_C = R[sk.child]
    err = rotation_log(R[sk.parent] @ sk.q_to_rotations_numpy(q_d) @ np.transpose(R_C, (0, 2, 1)))
    incidence = np.zeros((sk.n_joints, sk.n_dofs))
    incidence[sk.dof_joint, np.arange(sk.n_dofs)] = 1.0
    w_rel_d = incidence @ (sk.dof_axes_world(R) * v_d[:, None])
    w_ref = np.where(character[:, None] > 0.5, 0.0, w[sk.parent] + w_rel_d)
    tau_world = pd._kp[:, None] * err - pd._kd[:, None] * (w[sk.child] - w_ref)
    tau_child = np.einsum("jba,jb->ja", R_C, tau_world) * pd._scale
    tau = np.einsum("jab,jb->ja", R_C, tau_child) * (targets[L.strength] * targets[L.active])[:, None]
    R_pel = R[sk.root_body]
    e_root = rotation_log((targets[L.root].reshape(3, 3) @ R_pel.T)[None])[0]
    t_root = R_pel @ (pd._root_scale * (R_pel.T @ (pd._root_kp * e_root - pd._root_kd * w[sk.root_body])))
    forces = sv.foot_force
    total = forces[0] + forces[1]
    stance_hip, swing_hip = pd._hips[stance], pd._hips[1 - stance]
    tau[stance_hip] = 0.0
    if total > cfg.min_contact_force:
        ratio = min(max(forces[stance] / total, 0.0), 1.0)
        makeup = -tau[sk.root_children].sum(axis=0) - t_root
        tau[stance_hip] = ratio * makeup
        tau[swing_hip] = tau[swing_hip] + (1.0 - ratio) * makeup
    twist = tau[stance_hip][2]
    load = max(forces[stance], 0.0)
    flat = min(sv.heel_toe_force[2 * stance], sv.heel_toe_force[2 * stance + 1]) > cfg.grip_share * load
    spinning = abs(w[pd._feet[stance]][2]) > cfg.grip_spin_rate
    grip = (cfg.yaw_grip_flat if spinning else 0.0) if flat else cfg.yaw_grip
    if grip > 0 and abs(twist) > grip * load:
        tau[stance_hip][2] -= twist - np.sign(twist) * grip * load
    return tau


def two_link_ik_numpy(hip, target, normal, thigh, shank, min_reach, max_reach):
    L1, L2 = np.linalg.norm(thigh), np.linalg.norm(shank)
    r_vec = target - hip
    r = np.linalg.norm(r_vec)
    d = r_vec / r if r > 1e-9 else np.array([0.0, 0.0, -1.0])
    r = np.clip(r, max(min_reach * (L1 + L2), abs(L1 - L2) + 1e-6), max_reach * (L1 + L2))
    delta = np.arctan2(shank[0], -shank[2]) - np.arctan2(thigh[0], -thigh[2])
    knee = delta + np.arccos(np.clip((r * r - L1 * L1 - L2 * L2) / (2 * L1 * L2), -1.0, 1.0))
    c, s = np.cos(knee), np.sin(knee)
    a = thigh + np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]) @ shank
    a_hat = np.array([a[0], a[2]]) / np.hypot(a[0], a[2])
    n = normal - (normal @ d) * d
    n /= np.linalg.norm(n)
    q = np.cross(n, d)
    return np.column_stack([a_hat[0] * d + a_hat[1] * q, n, a_hat[1] * d - a_hat[0] * q]), knee


def swing_ik_numpy(ik: SwingIkSystem, sensors, gait_phase, foot_target) -> np.ndarray:
    sk, cfg = ik.skeleton, ik._cfg
    sv = SensorLayout(sk.n_bodies).unpack(sensors)
    swing = 1 - round(gait_phase[0])
    hip_j = ik._hips[swing]
    R_p = sv.R[sk.root_body]
    arm = R_p @ sk.pos_in_parent[hip_j]
    hip_world = sv.p[sk.root_body] + arm

    def solve(target):
        R_thigh, knee = two_link_ik_numpy(hip_world, target, R_p[:, 1], ik._thigh, ik._shank, cfg.min_reach, cfg.max_reach)
        R_rel = R_p.T @ R_thigh
        rpy = matrix_to_rpy((ik._F.T @ R_rel @ ik._F)[None])[0]
        qs, kq = ik._hip_q[swing], ik._knee_q[swing]
        return np.clip(rpy, sk.lower[qs], sk.upper[qs]), np.clip(knee, sk.lower[kq], sk.upper[kq]), R_rel

    rpy, knee, R_rel = solve(foot_target[:3])
    ahead = foot_target[:3] + (foot_target[3:] - (sv.v[sk.root_body] + np.cross(sv.w[sk.root_body], arm))) * cfg.dt
    _, knee2, R_rel2 = solve(ahead)
    w_F = np.clip(ik._F.T @ (rotation_log((R_rel2 @ R_rel.T)[None])[0] / cfg.dt), -cfg.max_rate, cfg.max_rate)
    return np.concatenate([[1.0], rpy, [knee], w_F, [np.clip((knee2 - knee) / cfg.dt, -cfg.max_rate, cfg.max_rate)]])


def test_pose_targets_pd_and_swing_ik_match_their_numpy_versions(bip, reference):
    plant, model, sk = bip
    targets_sys = PoseTargetsSystem(plant, model, PoseTargets(heading=0.1), reference)
    pd = PdTrackingSystem(plant, model, PdTracking(yaw_grip_flat=0.01), reference.ref.gains)
    ik = SwingIkSystem(plant, model, SwingIk())
    rng = np.random.default_rng(7)
    for trial in range(12):
        sensors = random_sensors(plant, model, sk, rng)
        gait_phase = np.array([trial % 2, rng.uniform(0, 1), 0, 0])
        angles = None if trial % 3 == 0 else reference.component_angles(gait_phase[1], rng.normal(0, 0.1, 2), rng.normal(0, 0.5, 2))
        targets = targets_sys.evaluate(sensors, gait_phase, angles)
        np.testing.assert_allclose(targets, pose_targets_numpy(targets_sys, sensors, gait_phase, angles), atol=TOL)
        targets[pd._tl.v] = rng.normal(0, 1, sk.n_dofs)
        sv = SensorLayout(sk.n_bodies).unpack(sensors)
        hip = sv.p[sk.root_body] + sv.R[sk.root_body] @ sk.pos_in_parent[ik._hips[1 - trial % 2]]
        foot_target = np.concatenate([hip + rng.uniform([-0.3, -0.2, -0.9], [0.4, 0.2, -0.4]), rng.normal(0, 0.5, 3)])
        swing = ik.evaluate(sensors, gait_phase, foot_target)
        np.testing.assert_allclose(swing, swing_ik_numpy(ik, sensors, gait_phase, foot_target), atol=1e-9)
        for s in (None, swing):
            np.testing.assert_allclose(
                pd.joint_torques(sensors, gait_phase, targets, s), pd_torques_numpy(pd, sensors, gait_phase, targets, s), atol=1e-9
            )
        R, knee = two_link_ik(hip, foot_target[:3], sv.R[sk.root_body][:, 1], ik._thigh, ik._shank, 0.3, 0.995)
        R_ref, knee_ref = two_link_ik_numpy(hip, foot_target[:3], sv.R[sk.root_body][:, 1], ik._thigh, ik._shank, 0.3, 0.995)
        np.testing.assert_allclose(R, R_ref, atol=TOL)
        assert knee == pytest.approx(knee_ref, abs=TOL)


def velocity_numpy(system: LearnedVelocityTunerSystem, sv, gait_phase, target, x) -> tuple[np.ndarray, np.ndarray]:
    """The tuner's virtual force and joint torques, as written before the kernel."""
    cfg, sk = system._cfg, system.skeleton
    stance = round(gait_phase[0])
    tau = np.zeros((sk.n_joints, 3))
    if sv.foot_force[stance] < cfg.min_contact_force:
        return np.zeros(3), tau
    Rh = yaw_matrix(heading_of(sv.R[system._pelvis]))
    sign = 1.0 if stance == 0 else -1.0
    v = (Rh.T @ sv.com_velocity)[:2] * [1.0, sign]
    d = (Rh.T @ (sv.com - sv.p[system._legs[stance][5]]))[:2] * [1.0, sign]
    S = system.state_layout
    # Both curves are relative to the (stance-mirrored) target; the COM is wanted half a step width inside the stance foot.
    vt = catmull_rom_uniform(x[S.curves].reshape(2, system._k), gait_phase[1]) + x[S.offset] + [target[0], sign * target[1]]
    d_des = -0.5 * target[2] * cfg.coronal_com_offset
    f0 = np.clip(cfg.kv_sagittal * (vt[0] - v[0]) * sk.total_mass, -cfg.max_sagittal, cfg.max_sagittal)
    f1 = sign * np.clip((cfg.kd_coronal * (d_des - d[1]) + cfg.kv_coronal * (vt[1] - v[1])) * sk.total_mass, -cfg.max_coronal, cfg.max_coronal)
    F = Rh @ np.array([f0, f1, 0.0])
    ankle, knee, hip, _, _, foot = system._legs[stance]
    r1, r2 = system.levers(sv, stance)
    t1 = -cross(r1, np.broadcast_to(F, r1.shape))
    R_f = sv.R[foot]
    local, w_local = R_f.T @ t1[0], R_f.T @ sv.w[foot]
    phi = gait_phase[1]
    if not sv.heel_toe_force[2 * stance + 1] > cfg.toe_force or phi < 0.2 or phi > 0.8 or abs(w_local[1]) > 1.0:
        local[1] = 0.0
    if (w_local[0] < -0.2 and local[0] > 0) or (w_local[0] > 0.2 and local[0] < 0) or abs(w_local[0]) > 1.0:
        local[0] = 0.0
    if local[1] > 0 and sv.heel_toe_force[2 * stance] < cfg.min_heel_share * max(sv.foot_force[stance], 1e-9):
        local[1] = 0.0
    local[0] = np.clip(local[0], -cfg.max_ankle_roll, cfg.max_ankle_roll)
    local[1] = np.clip(local[1], -cfg.max_ankle_pitch, cfg.max_ankle_pitch)
    tau[ankle], tau[knee], tau[hip] = R_f @ local, t1[1], t1[2]
    tau[system._back] = cross(r2, F)
    tau[hip] -= tau[system._back]
    return F, tau


def test_velocity_tuner_compensator_and_ipm_match_their_numpy_versions(bip, reference):
    plant, model, sk = bip
    tuner = LearnedVelocityTunerSystem(plant, model, LearnedVelocityTuner())
    comp = ForceFieldCompensatorSystem(plant, model, ForceFieldCompensator())
    ipm = ImmersedIpmSystem(plant, model, ImmersedIpm(alpha=0.15, beta=0.03), reference)
    S = tuner.state_layout
    rng = np.random.default_rng(8)
    for trial in range(12):
        sensors = random_sensors(plant, model, sk, rng)
        sv = SensorLayout(sk.n_bodies).unpack(sensors)
        stance = trial % 2
        gait_phase = np.array([stance, rng.uniform(0, 1), 0, 0])
        target = np.array([0.6, rng.normal(0, 0.1), 0.12])
        x = np.zeros(S.size)
        x[S.curves] = rng.normal(0.6, 0.2, 2 * tuner._k)
        x[S.offset] = rng.normal(0, 0.1, 2)
        x[S.valid] = 1.0
        F = tuner.force(sv, gait_phase, target, x)
        F_ref, tau_ref = velocity_numpy(tuner, sv, gait_phase, target, x)
        np.testing.assert_allclose(F, F_ref, atol=TOL)
        np.testing.assert_allclose(tuner.joint_torques(sv, gait_phase, F), tau_ref, atol=TOL)
        buoyancy, center = rng.normal(0, 50, (sk.n_bodies, 3)), sv.p + rng.normal(0, 0.02, (sk.n_bodies, 3))
        np.testing.assert_allclose(comp.joint_torques(sv.R, sv.p, stance), comp.joint_torques_numpy(sv.R, sv.p, stance), atol=1e-9)
        np.testing.assert_allclose(
            comp.joint_torques(sv.R, sv.p, stance, buoyancy, center),
            comp.joint_torques_numpy(sv.R, sv.p, stance, buoyancy, center),
            atol=1e-9,
        )
        delta = rng.normal(0, 0.05, 2)
        for use_ipm, planned in ((True, None), (False, None), (False, rng.normal(0.6, 0.1, 2))):
            P = ipm.placement(sv, stance, target, sv.com, sv.com_velocity, delta, use_ipm, planned)
            Rh = yaw_matrix(heading_of(sv.R[sk.root_body]))
            v = (Rh.T @ sv.com_velocity)[:2] if use_ipm else (target[:2] if planned is None else planned)
            dd = ipm_step(v, max(sv.com[2] - sv.p[ipm._feet[stance]][2], 0.1))
            out = -1.0 if stance == 0 else 1.0
            sag = np.clip(dd[0] - 0.15 * target[0] + delta[0], -0.3, 0.6)
            cor = np.clip(out * (dd[1] - 0.05 * target[1] + delta[1] + out * 0.5 * target[2]), -0.1, 0.35)
            np.testing.assert_allclose(P, [*(sv.com[:2] + (Rh @ [sag, out * cor, 0.0])[:2]), 0.0], atol=TOL)
