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

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.reference import ROLES, CompiledReference, mirror_rotations, role_joint, scenario_reference
from hydrowalk.control.reference_set import compose_role_rotations
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import Skeleton, clamp, heading_of, yaw_matrix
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
    yaw = heading_of(sv.R[skeleton.root_body])
    Rh = yaw_matrix(yaw)
    foot = skeleton.foot_bodies[stance]
    d = Rh.T @ (sv.com - sv.p[foot])
    v = Rh.T @ sv.com_velocity
    sign = 1.0 if stance == 0 else -1.0
    return Rh, np.array([d[0], sign * d[1], d[2]]), np.array([v[0], sign * v[1], v[2]]), yaw


@dataclasses.dataclass
class PoseTargets:
    """Joint targets from the reference controller's trajectories at the current phase."""

    reference: str = ""
    """Reference controller file; empty = the scenario's first ``controllers`` entry."""
    heading: float = 0.0
    """Desired heading (yaw of the pelvis) [rad]; 0 walks along world +x."""


class PoseTargetsSystem(LeafSystem):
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
    """``reference_angles`` (issue 5, ``!ReferenceCombiner``): blended component angles replacing the reference's own."""

    def __init__(self, plant, model, config: PoseTargets, reference: CompiledReference) -> None:
        super().__init__()
        sk = self.skeleton = Skeleton(plant, model)
        sk.foot_bodies = (sk.b("l_foot"), sk.b("r_foot"))
        self.reference = reference
        self._heading = config.heading
        self.layout = JointTargetLayout(sk.n_dofs, sk.n_joints)
        self._sl = SensorLayout(sk.n_bodies)
        # role -> joint for each stance; the root (role 0) is not a joint.
        self._roles = np.array([ROLES.index(r) for r in ROLES[1:]], dtype=int)
        self._role_joint = np.array([[sk.j(role_joint(r, s)) for r in ROLES[1:]] for s in (0, 1)], dtype=int)
        self._stance_hip = np.array([sk.j("l_hip"), sk.j("r_hip")], dtype=int)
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
        sk, ref, L = self.skeleton, self.reference, self.layout
        sv = self._sl.unpack(sensors)
        stance = round(gait_phase[0])
        phi = clamp(gait_phase[1], 0.0, 1.0)
        Rh, d, v, _ = stance_frame(sv, sk, stance)
        R_roles = ref.role_rotations(phi, d[:2], v[:2]) if angles is None else compose_role_rotations(ref, angles)
        strength_roles = ref.strengths(phi)
        if stance == 1:
            R_roles = mirror_rotations(R_roles)
        joints = self._role_joint[stance]
        # Per joint (in joint order): its role's rotation, frame flag and strength.
        R_target = np.empty((sk.n_joints, 3, 3))
        R_target[joints] = R_roles[self._roles]
        character = np.zeros(sk.n_joints)
        character[joints] = ref.frame[self._roles]
        strength = np.ones(sk.n_joints)
        strength[joints] = strength_roles[self._roles]
        R_parent = sv.R[sk.parent]
        R_char_rel = np.transpose(R_parent, (0, 2, 1)) @ (Rh[None] @ R_target)
        R_rel = np.where(character[:, None, None] > 0.5, R_char_rel, R_target)
        q = sk.clamp_q(sk.rotations_to_q(R_rel))
        active = np.ones(sk.n_joints)
        active[self._stance_hip[stance]] = 0.0
        out = np.zeros(L.size)
        out[L.q] = q
        out[L.character] = character
        out[L.strength] = strength
        out[L.active] = active
        out[L.root] = (yaw_matrix(self._heading) @ R_roles[0]).ravel()
        return out

    def _calc(self, context: Context, output: BasicVector) -> None:
        angles = self._angles.Eval(context) if self._angles.HasValue(context) else None
        output.SetFromVector(self.evaluate(self._sensors.Eval(context), self._phase.Eval(context), angles))


def make_pose_targets(config: PoseTargets, ctx: BuildContext) -> PoseTargetsSystem:
    ref = CompiledReference(scenario_reference(ctx, override=config.reference))
    return PoseTargetsSystem(ctx.plant, ctx.model, config, ref)


REGISTRY.add(PoseTargets, make_pose_targets)
