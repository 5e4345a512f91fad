"""Precomputed index arrays and batched kinematics of the character for the walking blocks.

``Skeleton`` is built once per block from the finalized plant and ``CharacterModel``.
Every per-step operation here is vectorized numpy over fixed arrays: no Python loop
over joints or bodies.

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

import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from hydrowalk.control.rotations import matrix_to_rpy, rpy_to_matrix
from hydrowalk.model.plant import CharacterModel

GRAVITY = 9.81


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
        self.ball = np.array([j for j, t in enumerate(self.joint_types) if t == "ball"], dtype=int)
        self.universal = np.array([j for j, t in enumerate(self.joint_types) if t == "universal"], dtype=int)
        self.hinge = np.array([j for j, t in enumerate(self.joint_types) if t == "revolute"], dtype=int)
        self.dof_offset = self.q_start - 7  # first joint-coordinate index of each joint
        self.ball_q = self.dof_offset[self.ball][:, None] + np.arange(3)[None]
        self.universal_q = self.dof_offset[self.universal][:, None] + np.arange(2)[None]
        self.hinge_q = self.dof_offset[self.hinge]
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
        self.root_children = np.array([j for j in range(self.n_joints) if self.parent[j] == self.root_body], dtype=int)


    # --- names ---------------------------------------------------------------------
    def j(self, name: str) -> int:
        return self.joint_index[name]

    def b(self, name: str) -> int:
        return self.body_index[name]

    # --- batched kinematics ----------------------------------------------------------
    def joint_positions_world(self, R: np.ndarray, p: np.ndarray) -> np.ndarray:
        """(14, 3) world positions of the joint centres from body rotations and COM positions."""
        return p[self.parent] + np.einsum("jab,jb->ja", R[self.parent], self.pos_in_parent)

    def torque_to_generalized(self, R: np.ndarray, tau_world: np.ndarray) -> np.ndarray:
        """Joint torques (14, 3) in world -> generalized forces of the joint DOFs (28,)."""
        axes = np.einsum("kab,kb->ka", R[self.dof_body], self.dof_axis)
        return np.einsum("ka,ka->k", axes, tau_world[self.dof_joint])

    def dof_axes_world(self, R: np.ndarray) -> np.ndarray:
        """(28, 3) world direction of each joint DOF's axis."""
        return np.einsum("kab,kb->ka", R[self.dof_body], self.dof_axis)

    def relative_rotations(self, R: np.ndarray) -> np.ndarray:
        """(14, 3, 3) R_PC of every joint from body rotations (15, 3, 3)."""
        return np.transpose(R[self.parent], (0, 2, 1)) @ R[self.child]

    def rotations_to_q(self, R_rel: np.ndarray) -> np.ndarray:
        """Joint relative rotations (14, 3, 3) -> joint coordinates (28,). Universal joints are
        decomposed as R_FM = Rx(a) Ry(b); hinges take the rotation-vector component on their axis."""
        q = np.zeros(self.n_dofs)
        if self.ball.size:
            F = self.R_PF[self.ball]
            R_FM = np.transpose(F, (0, 2, 1)) @ R_rel[self.ball] @ F
            q[self.ball_q] = matrix_to_rpy(R_FM)
        if self.universal.size:
            F = self.R_PF[self.universal]
            R_FM = np.transpose(F, (0, 2, 1)) @ R_rel[self.universal] @ F
            q[self.universal_q[:, 0]] = np.arctan2(R_FM[:, 2, 1], R_FM[:, 1, 1])
            q[self.universal_q[:, 1]] = np.arctan2(R_FM[:, 0, 2], R_FM[:, 0, 0])
        if self.hinge.size:
            # Pure rotation about the hinge axis a: sin = vee(R - R^T) / 2 . a, cos = (trace - 1) / 2.
            Rh = R_rel[self.hinge]
            a = self.hinge_axis
            sin = 0.5 * ((Rh[:, 2, 1] - Rh[:, 1, 2]) * a[:, 0] + (Rh[:, 0, 2] - Rh[:, 2, 0]) * a[:, 1] + (Rh[:, 1, 0] - Rh[:, 0, 1]) * a[:, 2])
            cos = 0.5 * (Rh[:, 0, 0] + Rh[:, 1, 1] + Rh[:, 2, 2] - 1.0)
            q[self.hinge_q] = np.arctan2(sin, cos)
        return q

    def q_to_rotations(self, q: np.ndarray) -> np.ndarray:
        """Joint coordinates (28,) -> relative rotations R_PC (14, 3, 3)."""
        out = np.empty((self.n_joints, 3, 3))
        if self.ball.size:
            F = self.R_PF[self.ball]
            out[self.ball] = F @ rpy_to_matrix(q[self.ball_q]) @ np.transpose(F, (0, 2, 1))
        if self.universal.size:
            F = self.R_PF[self.universal]
            a, b = q[self.universal_q[:, 0]], q[self.universal_q[:, 1]]
            ca, sa, cb, sb = np.cos(a), np.sin(a), np.cos(b), np.sin(b)
            R_FM = np.zeros((len(a), 3, 3))
            R_FM[:, 0, 0], R_FM[:, 0, 2] = cb, sb
            R_FM[:, 1, 0], R_FM[:, 1, 1], R_FM[:, 1, 2] = sa * sb, ca, -sa * cb
            R_FM[:, 2, 0], R_FM[:, 2, 1], R_FM[:, 2, 2] = -ca * sb, sa, ca * cb
            out[self.universal] = F @ R_FM @ np.transpose(F, (0, 2, 1))
        if self.hinge.size:
            out[self.hinge] = axis_angle_to_matrix(self.hinge_axis * q[self.hinge_q][:, None])
        return out

    def clamp_q(self, q: np.ndarray) -> np.ndarray:
        return clip(q, self.lower, self.upper)
