"""Precomputed index arrays and batched kinematics of the character for the walking blocks.

``Skeleton`` is built once per diagram from the finalized plant and ``CharacterModel`` and
handed to every block factory as ``BuildContext.skeleton`` (read-only: blocks never change it).
The per-step operations run as numba kernels over its fixed index arrays (module end;
the blocks' own kernels call them too); tests/test_control_kinematics.py checks them against
the plant's own kinematics and Jacobians.

Conventions
-----------
- Bodies are numbered in the order of the character file (``model.spec.bodies``);
  joints in the order of ``model.spec.joints`` (14 for the Bip).
- ``q_joints`` / ``v_joints`` are the plant's generalized positions / velocities
  without the floating base: ``q[7:]`` and ``v[6:]``.
- A *joint torque* is a world-frame 3-vector acting on the joint's child body (and
  its opposite on the parent). Its generalized force is the torque's component along
  each joint axis: ball joints along the three axes of the joint frame F (fixed in the
  parent), universal joints along F's x axis (parent) and M's y axis (child), hinges
  along the hinge axis. This equals J^T of the relative angular velocity (tested
  against the plant's Jacobians in tests/test_control_skeleton.py).
- The *relative rotation* of a joint is R_PC = R_WP^T R_WC (child in parent frame).
"""

import math

import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from hydrowalk._jit import njit
from hydrowalk.control.rotations import axis_angle_to_matrix3, matmul3, matrix_to_rpy3, rpy_to_matrix3
from hydrowalk.model.plant import CharacterModel

GRAVITY = 9.81
BALL, UNIVERSAL, HINGE = 0, 1, 2
"""Joint type codes of ``Skeleton.joint_code`` (the kernels below branch on them)."""


def axis_angle_to_matrix(w: np.ndarray) -> np.ndarray:
    """(n, 3) rotation vectors -> (n, 3, 3) rotation matrices (Rodrigues)."""
    angle = np.linalg.norm(w, axis=1)
    safe = np.where(angle < 1e-12, 1.0, angle)
    k = w / safe[:, None]
    K = np.zeros((w.shape[0], 3, 3))
    K[:, 0, 1], K[:, 0, 2] = -k[:, 2], k[:, 1]
    K[:, 1, 0], K[:, 1, 2] = k[:, 2], -k[:, 0]
    K[:, 2, 0], K[:, 2, 1] = -k[:, 1], k[:, 0]
    s, c = np.sin(angle)[:, None, None], (1.0 - np.cos(angle))[:, None, None]
    return np.eye(3)[None] + s * K + c * (K @ K)


def clamp(x: float, lo: float, hi: float) -> float:
    """Scalar clamp (np.clip costs microseconds on scalars)."""
    return lo if x < lo else hi if x > hi else float(x)


def clip(x: np.ndarray, lo, hi) -> np.ndarray:
    """Array clamp without np.clip's overhead."""
    return np.minimum(np.maximum(x, lo), hi)


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of 3-vectors or (n, 3) stacks (much cheaper than np.cross on small arrays)."""
    if a.ndim == 1 and b.ndim == 1:
        x0, x1, x2 = float(a[0]), float(a[1]), float(a[2])
        y0, y1, y2 = float(b[0]), float(b[1]), float(b[2])
        return np.array([x1 * y2 - x2 * y1, x2 * y0 - x0 * y2, x0 * y1 - x1 * y0])
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def yaw_matrix(yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def heading_of(R: np.ndarray) -> float:
    """Yaw of a rotation matrix: the angle of its x axis projected on the floor [rad]."""
    return float(np.arctan2(R[1, 0], R[0, 0]))


class Skeleton:
    """Index arrays of the character's bodies and joints inside a plant."""

    def __init__(self, plant: MultibodyPlant, model: CharacterModel) -> None:
        spec = model.spec
        self.plant = plant
        self.model = model
        self.body_names = [b.name for b in spec.bodies]
        self.body_index = {n: i for i, n in enumerate(self.body_names)}
        self.plant_body_index = np.array([int(model.bodies[n].index()) for n in self.body_names], dtype=int)
        self.masses = np.array([b.mass for b in spec.bodies], float)
        self.total_mass = float(self.masses.sum())
        self.joint_names = [j.name for j in spec.joints]
        self.joint_index = {n: i for i, n in enumerate(self.joint_names)}
        self.n_bodies = len(self.body_names)
        self.n_joints = len(self.joint_names)
        self.nq = plant.num_positions()
        self.nv = plant.num_velocities()
        self.joint_types = [j.type for j in spec.joints]
        self.parent = np.array([self.body_index[j.parent] for j in spec.joints], dtype=int)
        self.child = np.array([self.body_index[j.child] for j in spec.joints], dtype=int)
        self.pos_in_parent = np.array([j.position_in_parent for j in spec.joints], float)
        self.pos_in_child = np.array([j.position_in_child for j in spec.joints], float)
        self.R_PF = np.array([model.joint_frames[j.name].matrix() for j in spec.joints])
        self.q_start = np.array([model.position_slice(j.name).start for j in spec.joints], dtype=int)
        self.v_start = np.array([model.velocity_slice(j.name).start for j in spec.joints], dtype=int)
        self.ndof = np.array([j.num_dofs for j in spec.joints], dtype=int)
        self.n_dofs = int(self.ndof.sum())
        self.lower = np.zeros(self.n_dofs)
        self.upper = np.zeros(self.n_dofs)
        self.effort = np.zeros(self.n_dofs)
        for j, s in enumerate(spec.joints):
            sl = slice(self.q_start[j] - 7, self.q_start[j] - 7 + s.num_dofs)
            self.lower[sl], self.upper[sl], self.effort[sl] = s.lower, s.upper, s.effort_limit
        # Per generalized velocity (joint DOF): owning joint, body holding the axis, local axis.
        # The plant orders joint coordinates by its tree topology, not by the file's
        # order: every per-DOF array below is indexed by plant coordinate (q[7:], v[6:]).
        assert np.all(self.q_start - 7 == self.v_start - 6)
        dof_joint, dof_body, dof_axis = [], [], []
        for j, s in sorted(enumerate(spec.joints), key=lambda js: self.v_start[js[0]]):
            F = self.R_PF[j]
            if s.type == "ball":
                for a in range(3):
                    dof_joint.append(j)
                    dof_body.append(self.parent[j])
                    dof_axis.append(F[:, a])
            elif s.type == "universal":
                dof_joint += [j, j]
                dof_body += [self.parent[j], self.child[j]]
                dof_axis += [F[:, 0], F[:, 1]]
            else:
                dof_joint.append(j)
                dof_body.append(self.parent[j])
                dof_axis.append(np.asarray(s.axis, float))
        self.dof_joint = np.array(dof_joint, dtype=int)
        self.dof_body = np.array(dof_body, dtype=int)
        self.dof_axis = np.array(dof_axis, float)
        self.tree = (self.parent, self.pos_in_parent, self.dof_body, self.dof_axis, self.dof_joint)
        """The arrays of ``joint_positions_kernel`` and ``torque_to_generalized_kernel`` as one argument of a block's kernel."""
        self.hinge = np.array([j for j, t in enumerate(self.joint_types) if t == "revolute"], dtype=int)
        self.dof_offset = self.q_start - 7  # first joint-coordinate index of each joint
        self.hinge_axis = np.array([spec.joints[j].axis for j in self.hinge], float).reshape(-1, 3)
        # Chain bookkeeping: for each joint, the set of bodies in its subtree (child side).
        subtree = np.zeros((self.n_joints, self.n_bodies), dtype=bool)
        for j in reversed(range(self.n_joints)):
            subtree[j, self.child[j]] = True
            for k in range(self.n_joints):
                if self.parent[k] == self.child[j]:
                    subtree[j] |= subtree[k]
        self.subtree = subtree
        self.root_body = self.body_index[spec.root]
        # The feet (left, right), for the blocks that work relative to the stance foot.
        self.foot_bodies = tuple(self.body_index[n] for n in ("l_foot", "r_foot") if n in self.body_index)
        self.root_children = np.array([j for j in range(self.n_joints) if self.parent[j] == self.root_body], dtype=int)
        # For the kernels: type code and (hinges) axis of every joint, in joint order.
        codes = {"ball": BALL, "universal": UNIVERSAL, "revolute": HINGE}
        self.joint_code = np.array([codes[t] for t in self.joint_types], dtype=np.int64)
        self.joint_axis = np.zeros((self.n_joints, 3))
        self.joint_axis[self.hinge] = self.hinge_axis

    # --- names ---------------------------------------------------------------------
    def j(self, name: str) -> int:
        return self.joint_index[name]

    def b(self, name: str) -> int:
        return self.body_index[name]

    # --- batched kinematics ----------------------------------------------------------
    def joint_positions_world(self, R: np.ndarray, p: np.ndarray) -> np.ndarray:
        """(14, 3) world positions of the joint centres from body rotations and COM positions."""
        out = np.empty((self.n_joints, 3))
        joint_positions_kernel(R, p, self.parent, self.pos_in_parent, out)
        return out

    def torque_to_generalized(self, R: np.ndarray, tau_world: np.ndarray) -> np.ndarray:
        """Joint torques (14, 3) in world -> generalized forces of the joint DOFs (28,)."""
        out = np.empty(self.n_dofs)
        torque_to_generalized_kernel(R, np.ascontiguousarray(tau_world, dtype=float), self.dof_body, self.dof_axis, self.dof_joint, out)
        return out

    def dof_axes_world(self, R: np.ndarray) -> np.ndarray:
        """(28, 3) world direction of each joint DOF's axis."""
        return np.einsum("kab,kb->ka", R[self.dof_body], self.dof_axis)

    def relative_rotations(self, R: np.ndarray) -> np.ndarray:
        """(14, 3, 3) R_PC of every joint from body rotations (15, 3, 3)."""
        return np.transpose(R[self.parent], (0, 2, 1)) @ R[self.child]

    def rotations_to_q(self, R_rel: np.ndarray) -> np.ndarray:
        """Joint relative rotations (14, 3, 3) -> joint coordinates (28,). Universal joints are
        decomposed as R_FM = Rx(a) Ry(b); hinges take the rotation-vector component on their axis."""
        q = np.empty(self.n_dofs)
        rotations_to_q_kernel(np.ascontiguousarray(R_rel, dtype=float), self.joint_code, self.dof_offset, self.R_PF, self.joint_axis, q)
        return q

    def q_to_rotations(self, q: np.ndarray) -> np.ndarray:
        """Joint coordinates (28,) -> relative rotations R_PC (14, 3, 3)."""
        out = np.empty((self.n_joints, 3, 3))
        q_to_rotations_kernel(np.ascontiguousarray(q, dtype=float), self.joint_code, self.dof_offset, self.R_PF, self.joint_axis, out)
        return out

    def clamp_q(self, q: np.ndarray) -> np.ndarray:
        return clip(q, self.lower, self.upper)


# --- kernels (numba) -------------------------------------------------------------------
# The skeleton's per-tick kinematics with its index arrays passed in, so that the blocks'
# own kernels can call them too.


@njit
def joint_positions_kernel(R: np.ndarray, p: np.ndarray, parent: np.ndarray, pos_in_parent: np.ndarray, out: np.ndarray) -> None:
    """``out`` (n_joints, 3) = world joint centres p_P + R_P r_P."""
    for j in range(parent.shape[0]):
        b = parent[j]
        for a in range(3):
            out[j, a] = p[b, a] + (R[b, a, 0] * pos_in_parent[j, 0] + R[b, a, 1] * pos_in_parent[j, 1] + R[b, a, 2] * pos_in_parent[j, 2])


@njit
def torque_to_generalized_kernel(
    R: np.ndarray, tau: np.ndarray, dof_body: np.ndarray, dof_axis: np.ndarray, dof_joint: np.ndarray, out: np.ndarray
) -> None:
    """``out`` (n_dofs,) = world axis of each DOF . world torque of its joint."""
    for k in range(dof_body.shape[0]):
        b, j = dof_body[k], dof_joint[k]
        acc = 0.0
        for a in range(3):
            axis = R[b, a, 0] * dof_axis[k, 0] + R[b, a, 1] * dof_axis[k, 1] + R[b, a, 2] * dof_axis[k, 2]
            acc += axis * tau[j, a]
        out[k] = acc


@njit
def _conjugate(F: np.ndarray, M: np.ndarray, out: np.ndarray) -> None:
    """``out`` = F M F^T."""
    tmp = np.empty((3, 3))
    matmul3(F, M, tmp)
    for i in range(3):
        for j in range(3):
            out[i, j] = tmp[i, 0] * F[j, 0] + tmp[i, 1] * F[j, 1] + tmp[i, 2] * F[j, 2]


@njit
def rotations_to_q_kernel(
    R_rel: np.ndarray, code: np.ndarray, offset: np.ndarray, R_PF: np.ndarray, axis: np.ndarray, q: np.ndarray
) -> None:
    """``q`` (n_dofs,) = joint coordinates of the relative rotations R_rel (n_joints, 3, 3)."""
    R_FM = np.empty((3, 3))
    tmp = np.empty((3, 3))
    rpy = np.empty(3)
    for j in range(code.shape[0]):
        o = offset[j]
        if code[j] == HINGE:
            R = R_rel[j]
            a = axis[j]
            sin = 0.5 * ((R[2, 1] - R[1, 2]) * a[0] + (R[0, 2] - R[2, 0]) * a[1] + (R[1, 0] - R[0, 1]) * a[2])
            cos = 0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1.0)
            q[o] = math.atan2(sin, cos)
            continue
        F = R_PF[j]
        # R_FM = F^T R_rel F
        for r in range(3):
            for c in range(3):
                tmp[r, c] = F[0, r] * R_rel[j, 0, c] + F[1, r] * R_rel[j, 1, c] + F[2, r] * R_rel[j, 2, c]
        matmul3(tmp, F, R_FM)
        if code[j] == BALL:
            matrix_to_rpy3(R_FM, rpy)
            q[o], q[o + 1], q[o + 2] = rpy[0], rpy[1], rpy[2]
        else:
            q[o] = math.atan2(R_FM[2, 1], R_FM[1, 1])
            q[o + 1] = math.atan2(R_FM[0, 2], R_FM[0, 0])


@njit
def q_to_rotations_kernel(q: np.ndarray, code: np.ndarray, offset: np.ndarray, R_PF: np.ndarray, axis: np.ndarray, out: np.ndarray) -> None:
    """``out`` (n_joints, 3, 3) = relative rotations R_PC of the joint coordinates ``q``."""
    R_FM = np.empty((3, 3))
    for j in range(code.shape[0]):
        o = offset[j]
        if code[j] == HINGE:
            axis_angle_to_matrix3(axis[j, 0] * q[o], axis[j, 1] * q[o], axis[j, 2] * q[o], out[j])
            continue
        if code[j] == BALL:
            rpy_to_matrix3(q[o], q[o + 1], q[o + 2], R_FM)
        else:
            ca, sa, cb, sb = math.cos(q[o]), math.sin(q[o]), math.cos(q[o + 1]), math.sin(q[o + 1])
            R_FM[0, 0], R_FM[0, 1], R_FM[0, 2] = cb, 0.0, sb
            R_FM[1, 0], R_FM[1, 1], R_FM[1, 2] = sa * sb, ca, -sa * cb
            R_FM[2, 0], R_FM[2, 1], R_FM[2, 2] = -ca * sb, sa, ca * cb
        _conjugate(R_PF[j], R_FM, out[j])
