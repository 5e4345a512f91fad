"""``!PdTracking``: constant-gain PD towards the joint targets, SIMBICON root control.

Every joint's PD works on rotations: with R_WC the child's orientation and R_WD =
R_WP R(q_target) its target, the torque (world) is

    tau = R_WC (scale * R_WC^T (kp log(R_WD R_WC^T) - kd (w_C - w_ref))) * strength

with w_ref = w_P + (target relative velocity) for local targets and 0 for
character-frame targets (absolute damping). ``scale`` is the per-axis factor of the
reference controller in the child frame. For hinges this is the usual scalar PD.

Root (SIMBICON): a PD on the pelvis's world orientation towards the ``root`` target
(desired heading x root trajectory) gives the torque the pelvis should feel. The
stance hip has no target of its own: it makes up that torque, i.e. the stance and
swing hips together apply -(root torque) - (torques of the other joints on the
pelvis); the share of the stance hip is the stance foot's share of the vertical
ground force (1 when only the stance foot touches; the root is not controlled
when neither foot touches, as in Cartwheel-3d).

An optional ``swing_leg_targets`` input (from ``!SwingIk``) = [valid, 4 positions,
4 velocities] of the swing hip (ball, 3) and knee (1) replaces their targets with
local (parent-relative) ones.
"""

import dataclasses

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.pose_targets import JointTargetLayout
from hydrowalk.control.reference import CompiledReference, Gains, scenario_reference
from hydrowalk.control.rotations import rotation_log
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import Skeleton, clamp
from hydrowalk.registry import REGISTRY

SWING_LEG_TARGET_SIZE = 9


@dataclasses.dataclass
class PdTracking:
    """Constant-gain PD on every joint with SIMBICON root control through the hips."""

    reference: str = ""
    """Reference controller file holding the gains; empty = the scenario's first ``controllers`` entry."""
    gain_scale: float = 1.0
    """Multiplies every kp and kd [-] (1 = the reference's gains)."""
    min_contact_force: float = 5.0
    """Below this total vertical foot force the root is not controlled [N]."""
    yaw_grip: float = 0.02
    """While the stance sole is rolled onto its heel or its front (the other half carries less
    than ``grip_share`` of the load), the stance hip's vertical (yaw) torque is bounded by
    yaw_grip x the stance foot's vertical force: two spheres 3.5 cm either side of the
    sole's middle hold about friction 0.8 x 3.5 cm x load, so the stance foot does not
    spin [m]; 0 = no bound. (Bounding the flat foot too lets the pelvis yaw wander: worse.)"""
    yaw_grip_flat: float = 0.0
    """The same bound while heel and front both carry load (four sole spheres) [m]; 0 = no bound."""
    grip_share: float = 0.15
    """Share of the stance foot's load that heel and front must each carry to count as flat [-]."""


class PdTrackingSystem(LeafSystem):
    """Joint targets -> PD torques (generalized forces, size nv).

    .. pydrake_system::

        name: PdTracking
        input_ports:
        - sensors
        - gait_phase
        - joint_targets
        - swing_leg_targets (optional)
        output_ports:
        - pd_torque
    """

    optional_inputs = frozenset({"swing_leg_targets"})

    def __init__(self, plant, model, config: PdTracking, gains: dict[str, Gains]) -> None:
        super().__init__()
        sk = self.skeleton = Skeleton(plant, model)
        self._cfg = config
        s = config.gain_scale
        self._kp = np.array([gains[n].kp for n in sk.joint_names]) * s
        self._kd = np.array([gains[n].kd for n in sk.joint_names]) * s
        self._scale = np.array([gains[n].scale for n in sk.joint_names], float)
        root = gains["root"]
        self._root_kp, self._root_kd, self._root_scale = root.kp * s, root.kd * s, np.asarray(root.scale, float)
        self._hips = np.array([sk.j("l_hip"), sk.j("r_hip")], dtype=int)
        self._knees = np.array([sk.j("l_knee"), sk.j("r_knee")], dtype=int)
        # incidence[j, k] = 1 when DOF k belongs to joint j.
        self._incidence = np.zeros((sk.n_joints, sk.n_dofs))
        self._incidence[sk.dof_joint, np.arange(sk.n_dofs)] = 1.0
        self._hip_dofs = np.array([np.flatnonzero(sk.dof_joint == h) for h in self._hips])
        self._knee_dofs = np.array([np.flatnonzero(sk.dof_joint == k) for k in self._knees])
        self._sl = SensorLayout(sk.n_bodies)
        self._tl = JointTargetLayout(sk.n_dofs, sk.n_joints)
        self._sensors = self.DeclareVectorInputPort("sensors", self._sl.size)
        self._phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
        self._targets = self.DeclareVectorInputPort("joint_targets", self._tl.size)
        self._swing = self.DeclareVectorInputPort("swing_leg_targets", SWING_LEG_TARGET_SIZE)
        self.DeclareVectorOutputPort(
            "pd_torque",
            sk.nv,
            self._calc,
            prerequisites_of_calc={self._sensors.ticket(), self._phase.ticket(), self._targets.ticket(), self._swing.ticket()},
        )

    def joint_torques(self, sensors: np.ndarray, gait_phase: np.ndarray, targets: np.ndarray, swing: np.ndarray | None) -> np.ndarray:
        """World-frame joint torques (14, 3) including the root make-up at the hips."""
        sk, L = self.skeleton, self._tl
        sv = self._sl.unpack(sensors)
        stance = round(gait_phase[0])
        q_d = targets[L.q].copy()
        v_d = targets[L.v].copy()
        character = targets[L.character].copy()
        if swing is not None and swing[0] > 0.5:
            hip, knee = self._hip_dofs[1 - stance], self._knee_dofs[1 - stance]
            q_d[hip], q_d[knee] = swing[1:4], swing[4]
            v_d[hip], v_d[knee] = swing[5:8], swing[8]
            character[self._hips[1 - stance]] = 0.0
            character[self._knees[1 - stance]] = 0.0
        R, w = sv.R, sv.w
        R_P, R_C = R[sk.parent], R[sk.child]
        R_D = R_P @ sk.q_to_rotations(q_d)
        err = rotation_log(R_D @ np.transpose(R_C, (0, 2, 1)))
        axes = sk.dof_axes_world(R)
        w_rel_d = self._incidence @ (axes * v_d[:, None])
        w_ref = np.where(character[:, None] > 0.5, 0.0, w[sk.parent] + w_rel_d)
        tau_world = self._kp[:, None] * err - self._kd[:, None] * (w[sk.child] - w_ref)
        tau_child = np.einsum("jba,jb->ja", R_C, tau_world) * self._scale
        tau = np.einsum("jab,jb->ja", R_C, tau_child) * (targets[L.strength] * targets[L.active])[:, None]
        # Root: the torque the pelvis should feel, made up by the two hips.
        pelvis = sk.root_body
        R_pel = R[pelvis]
        R_root = targets[L.root].reshape(3, 3)
        e_root = rotation_log((R_root @ R_pel.T)[None])[0]
        t_root = R_pel @ (self._root_scale * (R_pel.T @ (self._root_kp * e_root - self._root_kd * w[pelvis])))
        forces = sv.foot_force
        total = forces[0] + forces[1]
        stance_hip, swing_hip = self._hips[stance], self._hips[1 - stance]
        tau[stance_hip] = 0.0
        if total > self._cfg.min_contact_force:
            ratio = clamp(forces[stance] / total, 0.0, 1.0)
            makeup = -tau[sk.root_children].sum(axis=0) - t_root
            tau[stance_hip] = ratio * makeup
            tau[swing_hip] = tau[swing_hip] + (1.0 - ratio) * makeup
        if self._cfg.yaw_grip > 0 or self._cfg.yaw_grip_flat > 0:
            # Vertical torque reaches the sole through the stance leg (knee and ankle axes are
            # horizontal): bound it to what the sole's friction can hold.
            axis = np.array([0.0, 0.0, 1.0])
            twist = float(tau[stance_hip] @ axis)
            load = max(float(forces[stance]), 0.0)
            heel, front = sv.heel_toe_force[2 * stance], sv.heel_toe_force[2 * stance + 1]
            flat = min(heel, front) > self._cfg.grip_share * load
            grip = self._cfg.yaw_grip_flat if flat else self._cfg.yaw_grip
            bound = grip * load
            if grip > 0 and abs(twist) > bound:
                tau[stance_hip] = tau[stance_hip] - (twist - np.sign(twist) * bound) * axis
        return tau

    def _calc(self, context: Context, output: BasicVector) -> None:
        swing = self._swing.Eval(context) if self._swing.HasValue(context) else None
        tau = self.joint_torques(self._sensors.Eval(context), self._phase.Eval(context), self._targets.Eval(context), swing)
        sk = self.skeleton
        out = np.zeros(sk.nv)
        out[6:] = sk.torque_to_generalized(self._sl.unpack(self._sensors.Eval(context)).R, tau)
        output.SetFromVector(out)


def make_pd_tracking(config: PdTracking, ctx: BuildContext) -> PdTrackingSystem:
    ref = scenario_reference(ctx, override=config.reference)
    CompiledReference(ref)
    return PdTrackingSystem(ctx.plant, ctx.model, config, ref.gains)


REGISTRY.add(PdTracking, make_pd_tracking)
