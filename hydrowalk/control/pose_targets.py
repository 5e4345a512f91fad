"""``!PoseTargets``: evaluate the reference controller at the current phase into joint targets.

Output ``joint_targets`` (layout ``JointTargetLayout``): for every joint DOF a target
position and velocity in the plant's joint coordinates, and per joint a damping mode
(1 = character frame: damp the child's absolute angular velocity; 0 = local: damp
the velocity relative to the parent), a torque strength factor and an active flag
(the stance hip is driven by the root torque instead, see ``!PdTracking``), plus the
pelvis's target orientation in the world (the root, 9 numbers, row-major).

Character-frame targets (``frame: character`` in the reference: pelvis-torso, head,
ankles, the swing hip) are orientations of the child body in the heading frame:
R_WC = R_heading R_target. They are turned into joint coordinates relative to the
parent's current orientation, so that ball and universal joint limits can be
enforced by clamping the target (Drake's SAP family has no multi-DOF joint limits).
The root target uses the *desired* heading (``heading``): that is the heading control
that keeps the walk straight.
"""

import dataclasses
import math

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk._jit import njit
from hydrowalk.build_context import BuildContext
from hydrowalk.control.catmull_rom import catmull_rom_rows
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.reference import ROLES, CompiledReference, role_joint, scenario_reference
from hydrowalk.control.reference.blending import compose_roles
from hydrowalk.control.rotations import matmul3, matmul3_tn
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import Skeleton, clamp, rotations_to_q_kernel, yaw_matrix
from hydrowalk.ports import ConnectedInputs
from hydrowalk.registry import REGISTRY


class JointTargetLayout:
    """Slices of the ``joint_targets`` vector (n DOFs, m joints)."""

    def __init__(self, n_dofs: int, n_joints: int) -> None:
        self.n_dofs, self.n_joints = n_dofs, n_joints
        o = 0
        self.q = slice(o, o + n_dofs)
        o += n_dofs
        self.v = slice(o, o + n_dofs)
        o += n_dofs
        self.character = slice(o, o + n_joints)
        o += n_joints
        self.strength = slice(o, o + n_joints)
        o += n_joints
        self.active = slice(o, o + n_joints)
        o += n_joints
        self.root = slice(o, o + 9)
        o += 9
        self.size = o


def stance_frame(sv, skeleton: Skeleton, stance: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Heading rotation, d and v in the stance-mirrored character frame, and the heading yaw.

    d = COM - stance foot COM and v = COM velocity, both in the heading frame; for
    right stance their coronal components are negated, so that left-stance reference
    data apply unchanged (the mirror image of the right-stance situation).
    """
    R = sv.R[skeleton.root_body]
    yaw = math.atan2(R[1, 0], R[0, 0])
    c, s, d0, d1, d2, v0, v1, v2 = stance_frame_values(R, sv.p[skeleton.foot_bodies[stance]], sv.com, sv.com_velocity, stance)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]), np.array([d0, d1, d2]), np.array([v0, v1, v2]), yaw


@njit
def stance_frame_values(
    R: np.ndarray, foot: np.ndarray, com: np.ndarray, vel: np.ndarray, stance: int
) -> tuple[float, float, float, float, float, float, float, float]:
    """``stance_frame`` as floats: cos and sin of the heading of the root rotation R, d (3) and v (3)."""
    yaw = math.atan2(R[1, 0], R[0, 0])
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy, dz = com[0] - foot[0], com[1] - foot[1], com[2] - foot[2]
    sign = 1.0 if stance == 0 else -1.0
    # Rh^T x with Rh = Rz(yaw), written out (Rh^T x = [c x0 + s x1, -s x0 + c x1, x2]).
    return c, s, c * dx + s * dy, sign * (-s * dx + c * dy), dz, c * vel[0] + s * vel[1], sign * (-s * vel[0] + c * vel[1]), vel[2]


@dataclasses.dataclass
class PoseTargets:
    """Joint targets from the reference controller's trajectories at the current phase."""

    reference: str = ""
    """Reference controller file; empty = the scenario's first ``controllers`` entry. Default empty."""
    heading: float = 0.0
    """Desired heading (yaw of the pelvis) [rad]; 0 walks along world +x. Default 0."""


class PoseTargetsSystem(ConnectedInputs, LeafSystem):
    """Reference trajectories -> joint targets.

    .. pydrake_system::

        name: PoseTargets
        input_ports:
        - sensors
        - gait_phase
        - reference_angles (optional)
        output_ports:
        - joint_targets
    """

    optional_inputs = frozenset({"reference_angles"})
    """``reference_angles`` (from ``!ReferenceCombiner``): blended component angles replacing the reference's own."""

    def __init__(self, plant, model, config: PoseTargets, reference: CompiledReference, skeleton: Skeleton | None = None) -> None:
        super().__init__()
        sk = self.skeleton = skeleton or Skeleton(plant, model)
        self.reference = reference
        self._heading = config.heading
        self.layout = JointTargetLayout(sk.n_dofs, sk.n_joints)
        self._sl = SensorLayout(sk.n_bodies)
        # role -> joint for each stance; the root (role 0) is not a joint.
        self._roles = np.array([ROLES.index(r) for r in ROLES[1:]], dtype=int)
        self._role_joint = np.array([[sk.j(role_joint(r, s)) for r in ROLES[1:]] for s in (0, 1)], dtype=int)
        self._stance_hip = np.array([sk.j("l_hip"), sk.j("r_hip")], dtype=int)
        self._frame = reference.frame.astype(np.int64)
        self._R_heading = yaw_matrix(self._heading)
        self._R_roles = np.empty((len(ROLES), 3, 3))
        self._strengths = np.empty(len(ROLES))
        # What ``pose_targets_from_angles`` takes after the inputs, but for ``out``: fixed at construction (one by one:
        # numba unboxes the arrays of a tuple argument slower than the same arrays on their own).
        st = reference.strength
        self._kernel_constants = (
            sk.root_body, reference.axes, reference.comp_slot, self._R_roles, st.x, st.coef, st.x0, st.inv_span, self._strengths,
            self._role_joint, self._frame, self._stance_hip, self._R_heading, sk.parent, sk.joint_code, sk.dof_offset, sk.R_PF,
            sk.joint_axis, sk.lower, sk.upper,
        )  # fmt: skip
        self._sensors = self.DeclareVectorInputPort("sensors", self._sl.size)
        self._phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
        self._angles = self.DeclareVectorInputPort("reference_angles", max(reference.n_components, 1))
        self.DeclareVectorOutputPort(
            "joint_targets",
            self.layout.size,
            self._calc,
            prerequisites_of_calc={self._sensors.ticket(), self._phase.ticket(), self._angles.ticket()},
        )

    def evaluate(self, sensors: np.ndarray, gait_phase: np.ndarray, angles: np.ndarray | None = None) -> np.ndarray:
        """The ``joint_targets`` of the component ``angles`` (None: the reference's own at the phase, with
        the balance feedback of d and v in the stance frame)."""
        if angles is None:
            _, d, v, _ = stance_frame(self._sl.unpack(sensors), self.skeleton, round(float(gait_phase[0])))
            angles = self.reference.component_angles(clamp(gait_phase[1], 0.0, 1.0), d[:2], v[:2])
        out = np.zeros(self.layout.size)
        pose_targets_from_angles(
            np.ascontiguousarray(sensors, dtype=float), self._sl.n, np.ascontiguousarray(gait_phase, dtype=float),
            np.ascontiguousarray(angles, dtype=float), *self._kernel_constants, out,
        )  # fmt: skip
        return out

    def _calc(self, context: Context, output: BasicVector) -> None:
        if not self.has_input(self._angles, context):
            output.SetFromVector(self.evaluate(self._sensors.Eval(context), self._phase.Eval(context)))
            return
        out = output.get_mutable_value()
        out.fill(0.0)
        pose_targets_from_angles(
            self._sensors.Eval(context), self._sl.n, self._phase.Eval(context), self._angles.Eval(context), *self._kernel_constants, out
        )


@njit
def pose_targets_from_angles(
    sensors: np.ndarray,
    n: int,
    gait_phase: np.ndarray,
    angles: np.ndarray,
    root: int,
    axes: np.ndarray,
    comp_slot: np.ndarray,
    R_roles: np.ndarray,
    sx: np.ndarray,
    scoef: np.ndarray,
    sx0: np.ndarray,
    sinv: np.ndarray,
    strengths: np.ndarray,
    role_joints: np.ndarray,
    frame: np.ndarray,
    stance_hips: np.ndarray,
    R_heading: np.ndarray,
    parent: np.ndarray,
    code: np.ndarray,
    offset: np.ndarray,
    R_PF: np.ndarray,
    axis: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    out: np.ndarray,
) -> None:
    """``out`` (zeroed) = the ``joint_targets`` (``JointTargetLayout``, target velocities left 0) of the
    component ``angles`` from the ``sensors`` vector of n bodies; ``role_joints`` and ``stance_hips`` of
    both stances.

    The role rotations (``compose_roles``, into ``R_roles``; left stance) and the role strengths at the
    clamped phase (the strength table sx, scoef, sx0, sinv; into ``strengths``). Role r > 0 drives joint
    ``role_joints[stance, r - 1]``; for right stance its rotation is mirrored (M R M, M = diag(1, -1, 1):
    a sign flip of four entries). Character-frame targets become R_P^T Rh R_target relative to the
    parent's current rotation, Rh the heading of the root; q is clamped to the limits.
    """
    stance = round(gait_phase[0])
    phi = gait_phase[1]
    phi = 0.0 if phi < 0.0 else 1.0 if phi > 1.0 else phi
    R = sensors[: 9 * n].reshape(n, 3, 3)
    yaw = math.atan2(R[root, 1, 0], R[root, 0, 0])
    c, s = math.cos(yaw), math.sin(yaw)
    Rh = np.zeros((3, 3))
    Rh[0, 0], Rh[0, 1], Rh[1, 0], Rh[1, 1], Rh[2, 2] = c, -s, s, c, 1.0
    compose_roles(axes, angles, comp_slot, R_roles)
    catmull_rom_rows(sx, scoef, sx0, sinv, phi, strengths)
    role_joint, stance_hip = role_joints[stance], stance_hips[stance]
    n_joints, n_dofs = role_joint.shape[0], lower.shape[0]
    o_char, o_strength, o_active, o_root = 2 * n_dofs, 2 * n_dofs + n_joints, 2 * n_dofs + 2 * n_joints, 2 * n_dofs + 3 * n_joints
    R_rel = np.empty((n_joints, 3, 3))
    target = np.empty((3, 3))
    tmp = np.empty((3, 3))
    for r in range(1, n_joints + 1):
        j = role_joint[r - 1]
        target[:, :] = R_roles[r]
        if stance == 1:
            target[0, 1], target[1, 0], target[1, 2], target[2, 1] = -target[0, 1], -target[1, 0], -target[1, 2], -target[2, 1]
        if frame[r] == 1:
            matmul3(Rh, target, tmp)
            matmul3_tn(R[parent[j]], tmp, R_rel[j])
        else:
            R_rel[j] = target
        out[o_char + j] = float(frame[r])
        out[o_strength + j] = strengths[r]
        out[o_active + j] = 0.0 if j == stance_hip else 1.0
    q = out[:n_dofs]
    rotations_to_q_kernel(R_rel, code, offset, R_PF, axis, q)
    for k in range(n_dofs):
        q[k] = min(max(q[k], lower[k]), upper[k])
    target[:, :] = R_roles[0]
    if stance == 1:
        target[0, 1], target[1, 0], target[1, 2], target[2, 1] = -target[0, 1], -target[1, 0], -target[1, 2], -target[2, 1]
    matmul3(R_heading, target, tmp)
    for a in range(3):
        for b in range(3):
            out[o_root + 3 * a + b] = tmp[a, b]


def make_pose_targets(config: PoseTargets, ctx: BuildContext) -> PoseTargetsSystem:
    ref = CompiledReference(scenario_reference(ctx, override=config.reference))
    return PoseTargetsSystem(ctx.plant, ctx.model, config, ref, skeleton=ctx.skeleton)


REGISTRY.add(PoseTargets, make_pose_targets)
