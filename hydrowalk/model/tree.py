"""The plant's kinematic tree as index arrays, and numba kernels over it.

``PlantTree`` reads a finalized MultibodyPlant once: for every body in topological order
(parents before children) its parent body, its inboard joint's type, the fixed poses of the
joint's frames (F on the parent, M on the child) and the joint's first position and velocity.
Two kernels then work from the plant's state vector x = [q; v] alone:

- ``tree_kinematics``: every body's world pose and spatial velocity (the ``body_kinematics``
  layout of ``hydrowalk.body_kinematics``), a forward pass X_WB = X_WP X_PF X_FM(q) X_MB,
  V_WB = V_WP shifted to Bo + R_WF V_FM(q, v) shifted from Mo to Bo;
- ``tree_generalized_force``: the generalized force J^T F of spatial forces applied at the body
  origins (world frame), a backward pass that sums each subtree's force about the joint origin
  Mo and projects it on the joint's velocity directions.

Joint conventions, Drake's (tests/test_plant_tree.py checks both kernels against the plant):

- weld: no coordinates; X_FM fixed.
- revolute: R_FM = rotation about the unit axis a (same in F and M) by q; w_FM = a v.
- prismatic: p_FM = a q; v_FM = a v.
- universal: R_FM = Rx(q0) Ry(q1); w_FM = x_F v0 + y_I v1, y_I = Rx(q0) y the intermediate axis.
- ball_rpy: q = [roll, pitch, yaw], R_FM = Rz(yaw) Ry(pitch) Rx(roll); v = w_FM expressed in F.
- quaternion_floating: q = [qw, qx, qy, qz, p_FM]; v = [w_FM, v_FM], both expressed in F.
"""

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import BodyIndex

from hydrowalk._jit import njit
from hydrowalk.buffers import writable
from hydrowalk.errors import ConfigError

WELD, REVOLUTE, PRISMATIC, UNIVERSAL, BALL_RPY, QUATERNION_FLOATING = 0, 1, 2, 3, 4, 5
"""Joint type codes of ``PlantTree.joint_type``."""
JOINT_TYPES = {
    "weld": WELD,
    "revolute": REVOLUTE,
    "prismatic": PRISMATIC,
    "universal": UNIVERSAL,
    "ball_rpy": BALL_RPY,
    "quaternion_floating": QUATERNION_FLOATING,
}
ORDER, PARENT, TYPE, Q_START, V_START = 0, 1, 2, 3, 4
"""Columns of ``PlantTree.topology``."""
KINEMATICS_SIZE = 18
"""Entries per body of a kinematics vector: X_WB as [R | p] row-major (12), w_WB (3), v_WBo (3)."""


class PlantTree:
    """Topology and fixed frame poses of a finalized plant, in the kernels' layout.

    Rows follow ``order`` (topological: a body's parent comes before it); every array is
    indexed by row, body numbers are BodyIndex values.
    """

    def __init__(self, plant: MultibodyPlant) -> None:
        if not plant.is_finalized():
            raise ConfigError("PlantTree: the plant must be finalized")
        self.num_bodies = plant.num_bodies()
        self.nq, self.nv = plant.num_positions(), plant.num_velocities()
        inboard = {}
        for joint_index in plant.GetJointIndices():
            joint = plant.get_joint(joint_index)
            if joint.type_name() not in JOINT_TYPES:
                raise ConfigError(f"PlantTree: joint {joint.name()!r} of type {joint.type_name()!r}; supported: {', '.join(JOINT_TYPES)}")
            inboard[int(joint.child_body().index())] = joint
        depth = {0: 0}

        def depth_of(body: int) -> int:
            if body not in depth:
                if body not in inboard:
                    raise ConfigError(f"PlantTree: body {plant.get_body(BodyIndex(body)).name()!r} has no inboard joint")
                depth[body] = depth_of(int(inboard[body].parent_body().index())) + 1
            return depth[body]

        order = sorted(range(1, self.num_bodies), key=lambda b: (depth_of(b), b))
        n = len(order)
        self.topology = np.zeros((n, 5), dtype=np.int64)
        """Per row: the body, its parent body, the inboard joint's type code, first position and
        first velocity (columns ``ORDER``, ``PARENT``, ``TYPE``, ``Q_START``, ``V_START``)."""
        self.order, self.parent, self.joint_type, self.q_start, self.v_start = self.topology.T
        self.order[:] = order
        self.X_PF = np.zeros((n, 3, 4))
        """Pose of the joint frame F in the parent body's frame (a weld's X_FM folded in)."""
        self.X_MB = np.zeros((n, 3, 4))
        """Pose of the child body's frame in the joint frame M."""
        self.axis = np.zeros((n, 3))
        """Unit axis of a revolute or prismatic joint, in F (and M)."""
        for row, body in enumerate(order):
            joint = inboard[body]
            code = JOINT_TYPES[joint.type_name()]
            self.parent[row] = int(joint.parent_body().index())
            self.joint_type[row] = code
            self.q_start[row] = joint.position_start()
            self.v_start[row] = joint.velocity_start()
            X_PF = joint.frame_on_parent().GetFixedPoseInBodyFrame()
            if code == WELD:
                X_PF = X_PF.multiply(joint.X_FM())
            self.X_PF[row] = X_PF.GetAsMatrix34()
            self.X_MB[row] = joint.frame_on_child().GetFixedPoseInBodyFrame().inverse().GetAsMatrix34()
            if code == REVOLUTE:
                self.axis[row] = joint.revolute_axis()
            elif code == PRISMATIC:
                self.axis[row] = joint.translation_axis()

    def kinematics(self, state: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """Every body's pose and spatial velocity (``KINEMATICS_SIZE`` per body, BodyIndex order) from
        the plant's state [q; v]."""
        out = writable(out, KINEMATICS_SIZE * self.num_bodies)
        tree_kinematics(state, self.nq, self.topology, self.X_PF, self.X_MB, self.axis, out)
        return out

    def generalized_force(self, kinematics: np.ndarray, forces: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """J^T F (nv) of the spatial forces ``forces`` (one row [torque, force] per body, BodyIndex order,
        world frame, about the body origin) at the bodies' poses in ``kinematics``. ``forces`` is used
        as the kernel's work array: its rows are overwritten."""
        out = writable(out, self.nv)
        tree_generalized_force(kinematics, forces, self.topology, self.X_PF, self.X_MB, self.axis, out)
        return out


@njit
def _rotation_about(a: np.ndarray, angle: float, R: np.ndarray) -> None:
    c, s = np.cos(angle), np.sin(angle)
    t = 1.0 - c
    x, y, z = a[0], a[1], a[2]
    R[0, 0], R[0, 1], R[0, 2] = t * x * x + c, t * x * y - s * z, t * x * z + s * y
    R[1, 0], R[1, 1], R[1, 2] = t * x * y + s * z, t * y * y + c, t * y * z - s * x
    R[2, 0], R[2, 1], R[2, 2] = t * x * z - s * y, t * y * z + s * x, t * z * z + c


@njit
def _joint_motion(code: int, q: np.ndarray, v: np.ndarray, qs: int, vs: int, axis: np.ndarray, R: np.ndarray, p: np.ndarray, w: np.ndarray, u: np.ndarray) -> None:
    """X_FM = [R | p] and V_FM = [w, u] (in F, u the velocity of Mo) of one joint."""
    R[:, :] = 0.0
    p[:] = 0.0
    w[:] = 0.0
    u[:] = 0.0
    if code == WELD:
        R[0, 0] = R[1, 1] = R[2, 2] = 1.0
    elif code == REVOLUTE:
        _rotation_about(axis, q[qs], R)
        for a in range(3):
            w[a] = axis[a] * v[vs]
    elif code == PRISMATIC:
        R[0, 0] = R[1, 1] = R[2, 2] = 1.0
        for a in range(3):
            p[a] = axis[a] * q[qs]
            u[a] = axis[a] * v[vs]
    elif code == UNIVERSAL:
        c0, s0, c1, s1 = np.cos(q[qs]), np.sin(q[qs]), np.cos(q[qs + 1]), np.sin(q[qs + 1])
        # Rx(q0) Ry(q1)
        R[0, 0], R[0, 1], R[0, 2] = c1, 0.0, s1
        R[1, 0], R[1, 1], R[1, 2] = s0 * s1, c0, -s0 * c1
        R[2, 0], R[2, 1], R[2, 2] = -c0 * s1, s0, c0 * c1
        w[0] = v[vs]
        w[1] = c0 * v[vs + 1]
        w[2] = s0 * v[vs + 1]
    elif code == BALL_RPY:
        cr, sr = np.cos(q[qs]), np.sin(q[qs])
        cp, sp = np.cos(q[qs + 1]), np.sin(q[qs + 1])
        cy, sy = np.cos(q[qs + 2]), np.sin(q[qs + 2])
        # Rz(yaw) Ry(pitch) Rx(roll)
        R[0, 0], R[0, 1], R[0, 2] = cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr
        R[1, 0], R[1, 1], R[1, 2] = sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr
        R[2, 0], R[2, 1], R[2, 2] = -sp, cp * sr, cp * cr
        for a in range(3):
            w[a] = v[vs + a]
    else:  # QUATERNION_FLOATING
        qw, qx, qy, qz = q[qs], q[qs + 1], q[qs + 2], q[qs + 3]
        s = 2.0 / (qw * qw + qx * qx + qy * qy + qz * qz)
        R[0, 0], R[0, 1], R[0, 2] = 1.0 - s * (qy * qy + qz * qz), s * (qx * qy - qw * qz), s * (qx * qz + qw * qy)
        R[1, 0], R[1, 1], R[1, 2] = s * (qx * qy + qw * qz), 1.0 - s * (qx * qx + qz * qz), s * (qy * qz - qw * qx)
        R[2, 0], R[2, 1], R[2, 2] = s * (qx * qz - qw * qy), s * (qy * qz + qw * qx), 1.0 - s * (qx * qx + qy * qy)
        for a in range(3):
            p[a] = q[qs + 4 + a]
            w[a] = v[vs + a]
            u[a] = v[vs + 3 + a]


@njit
def _joint_frame_in_world(Pr: np.ndarray, X_PF: np.ndarray, R_WF: np.ndarray, p_WF: np.ndarray) -> None:
    """X_WF = X_WP X_PF, the parent's pose ``Pr`` in the kinematics layout."""
    for i in range(3):
        for j in range(3):
            R_WF[i, j] = Pr[4 * i] * X_PF[0, j] + Pr[4 * i + 1] * X_PF[1, j] + Pr[4 * i + 2] * X_PF[2, j]
        p_WF[i] = Pr[4 * i] * X_PF[0, 3] + Pr[4 * i + 1] * X_PF[1, 3] + Pr[4 * i + 2] * X_PF[2, 3] + Pr[4 * i + 3]


@njit
def tree_kinematics(state: np.ndarray, nq: int, topology: np.ndarray, X_PF: np.ndarray, X_MB: np.ndarray, axis: np.ndarray, out: np.ndarray) -> None:
    """``out`` = every body's [R_WB | p_WBo] (row-major), w_WB and v_WBo (world) from state = [q; v]
    (``PlantTree`` arrays; body b's entries start at 18 b; the world body's are the identity and zero)."""
    q, v = state[:nq], state[nq:]
    table = out.reshape(-1, 18)
    table[0, :] = 0.0
    table[0, 0] = table[0, 5] = table[0, 10] = 1.0
    R_FM, p_FM, w_FM, u_FM = np.empty((3, 3)), np.empty(3), np.empty(3), np.empty(3)
    R_WF, p_WF, R_WM, p_WM = np.empty((3, 3)), np.empty(3), np.empty((3, 3)), np.empty(3)
    w_F, u_F = np.empty(3), np.empty(3)
    for row in range(topology.shape[0]):
        b, P = topology[row, ORDER], topology[row, PARENT]
        _joint_motion(topology[row, TYPE], q, v, topology[row, Q_START], topology[row, V_START], axis[row], R_FM, p_FM, w_FM, u_FM)
        Pr = table[P]
        _joint_frame_in_world(Pr, X_PF[row], R_WF, p_WF)
        # X_WM = X_WF X_FM; V_FM in world: w_F, u_F
        for i in range(3):
            for j in range(3):
                R_WM[i, j] = R_WF[i, 0] * R_FM[0, j] + R_WF[i, 1] * R_FM[1, j] + R_WF[i, 2] * R_FM[2, j]
            p_WM[i] = R_WF[i, 0] * p_FM[0] + R_WF[i, 1] * p_FM[1] + R_WF[i, 2] * p_FM[2] + p_WF[i]
            w_F[i] = R_WF[i, 0] * w_FM[0] + R_WF[i, 1] * w_FM[1] + R_WF[i, 2] * w_FM[2]
            u_F[i] = R_WF[i, 0] * u_FM[0] + R_WF[i, 1] * u_FM[1] + R_WF[i, 2] * u_FM[2]
        Br = table[b]
        # X_WB = X_WM X_MB
        for i in range(3):
            for j in range(3):
                Br[4 * i + j] = R_WM[i, 0] * X_MB[row, 0, j] + R_WM[i, 1] * X_MB[row, 1, j] + R_WM[i, 2] * X_MB[row, 2, j]
            Br[4 * i + 3] = R_WM[i, 0] * X_MB[row, 0, 3] + R_WM[i, 1] * X_MB[row, 1, 3] + R_WM[i, 2] * X_MB[row, 2, 3] + p_WM[i]
        # w_WB = w_WP + w_F; v_WBo = v_WPo + w_WP x r_PoBo + u_F + w_F x r_MoBo
        r0, r1, r2 = Br[3] - Pr[3], Br[7] - Pr[7], Br[11] - Pr[11]
        m0, m1, m2 = Br[3] - p_WM[0], Br[7] - p_WM[1], Br[11] - p_WM[2]
        wp0, wp1, wp2 = Pr[12], Pr[13], Pr[14]
        Br[12], Br[13], Br[14] = wp0 + w_F[0], wp1 + w_F[1], wp2 + w_F[2]
        Br[15] = Pr[15] + (wp1 * r2 - wp2 * r1) + u_F[0] + (w_F[1] * m2 - w_F[2] * m1)
        Br[16] = Pr[16] + (wp2 * r0 - wp0 * r2) + u_F[1] + (w_F[2] * m0 - w_F[0] * m2)
        Br[17] = Pr[17] + (wp0 * r1 - wp1 * r0) + u_F[2] + (w_F[0] * m1 - w_F[1] * m0)


@njit
def tree_generalized_force(
    kinematics: np.ndarray, forces: np.ndarray, topology: np.ndarray, X_PF: np.ndarray, X_MB: np.ndarray, axis: np.ndarray, out: np.ndarray
) -> None:
    """``out`` (nv) = J^T F of spatial forces ``forces`` (n bodies x 6, [torque, force] about each body
    origin, world) at the poses of ``kinematics`` (``tree_kinematics`` layout). ``forces`` is
    overwritten by the subtree sums."""
    out[:] = 0.0
    table = kinematics.reshape(-1, 18)
    R_WF, p_WF, R_WM, p_M = np.empty((3, 3)), np.empty(3), np.empty((3, 3)), np.empty(3)
    for row in range(topology.shape[0] - 1, -1, -1):
        b, P, code = topology[row, ORDER], topology[row, PARENT], topology[row, TYPE]
        Br, Pr, F = table[b], table[P], forces[b]
        if code != WELD:
            # R_WM = R_WB R_MB^T, p_WMo = p_WBo - R_WM p_MB
            _joint_frame_in_world(Pr, X_PF[row], R_WF, p_WF)
            for i in range(3):
                for j in range(3):
                    R_WM[i, j] = Br[4 * i] * X_MB[row, j, 0] + Br[4 * i + 1] * X_MB[row, j, 1] + Br[4 * i + 2] * X_MB[row, j, 2]
            for i in range(3):
                p_M[i] = Br[4 * i + 3] - (R_WM[i, 0] * X_MB[row, 0, 3] + R_WM[i, 1] * X_MB[row, 1, 3] + R_WM[i, 2] * X_MB[row, 2, 3])
            # The subtree's torque about Mo.
            d0, d1, d2 = Br[3] - p_M[0], Br[7] - p_M[1], Br[11] - p_M[2]
            f0, f1, f2 = F[3], F[4], F[5]
            t0 = F[0] + d1 * f2 - d2 * f1
            t1 = F[1] + d2 * f0 - d0 * f2
            t2 = F[2] + d0 * f1 - d1 * f0
            vs = topology[row, V_START]
            if code == REVOLUTE or code == PRISMATIC:
                e0 = R_WF[0, 0] * axis[row, 0] + R_WF[0, 1] * axis[row, 1] + R_WF[0, 2] * axis[row, 2]
                e1 = R_WF[1, 0] * axis[row, 0] + R_WF[1, 1] * axis[row, 1] + R_WF[1, 2] * axis[row, 2]
                e2 = R_WF[2, 0] * axis[row, 0] + R_WF[2, 1] * axis[row, 1] + R_WF[2, 2] * axis[row, 2]
                if code == REVOLUTE:
                    out[vs] = e0 * t0 + e1 * t1 + e2 * t2
                else:
                    out[vs] = e0 * f0 + e1 * f1 + e2 * f2
            elif code == UNIVERSAL:
                # x of F, then the intermediate y axis, which is M's y axis (Ry leaves it fixed).
                out[vs] = R_WF[0, 0] * t0 + R_WF[1, 0] * t1 + R_WF[2, 0] * t2
                out[vs + 1] = R_WM[0, 1] * t0 + R_WM[1, 1] * t1 + R_WM[2, 1] * t2
            else:  # BALL_RPY and QUATERNION_FLOATING: w_FM (and v_FM) expressed in F
                for a in range(3):
                    out[vs + a] = R_WF[0, a] * t0 + R_WF[1, a] * t1 + R_WF[2, a] * t2
                if code == QUATERNION_FLOATING:
                    for a in range(3):
                        out[vs + 3 + a] = R_WF[0, a] * f0 + R_WF[1, a] * f1 + R_WF[2, a] * f2
        if P != 0:
            # The subtree's force moves to the parent, its torque about the parent's origin.
            r0, r1, r2 = Br[3] - Pr[3], Br[7] - Pr[7], Br[11] - Pr[11]
            G = forces[P]
            G[0] += F[0] + r1 * F[5] - r2 * F[4]
            G[1] += F[1] + r2 * F[3] - r0 * F[5]
            G[2] += F[2] + r0 * F[4] - r1 * F[3]
            G[3] += F[3]
            G[4] += F[4]
            G[5] += F[5]
