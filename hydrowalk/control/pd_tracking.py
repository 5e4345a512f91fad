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

In water the stance knee's PD torque is scaled by min(1, w / w_full)^p, where w = 1 - B / (M g)
is the share of the character's weight that buoyancy B leaves on its legs (optional
``buoyancy_force`` input, per body, world; w = 1 when it is not connected), p is
``stance_knee_weight_exponent`` and w_full ``stance_knee_full_weight_share``.

``stance_knee_rise_damping`` = c > 0 adds c max(0, v_z) to the stance knee's generalized force
(positive bends it) while the stance foot carries more than ``min_contact_force``, v_z the COM's
vertical velocity: a knee that lands bent is straightened by its PD within the first 40 % of the
stance and lifts the COM at 0.3-0.5 m/s, more than the straight leg can follow, so that the body
leaves the stance foot in mid-stance (docs/ROBUSTNESS.md#why-the-stance-load-swings-to-zero-the-knee-lands-bent-and-throws-the-body-up).

With ``yaw_excess_to_swing_hip`` the swing hip applies what the sole's grip bound takes from the
stance hip's yaw make-up; ``swing_twist_excess_bound`` stops that once the swing hip's twist
coordinate is past it and the excess would twist it further, and ``shallow_swing_twist_excess_bound``
replaces that bound while w >= ``shallow_weight_share`` (w = 1 without the input).

An optional ``swing_leg_targets`` input (from ``!SwingIk``) = [valid, 4 positions,
4 velocities] of the swing hip (ball, 3) and knee (1) replaces their targets with
local (parent-relative) ones.
"""

import dataclasses
import math

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk._jit import njit
from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.pose_targets import JointTargetLayout
from hydrowalk.control.reference import CompiledReference, Gains, scenario_reference
from hydrowalk.control.rotations import matmul3, matmul3_nt, matmul3_tn, rotation_log3
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import GRAVITY, Skeleton, q_to_rotations_kernel, torque_to_generalized_kernel
from hydrowalk.errors import ConfigError
from hydrowalk.ports import ConnectedInputs
from hydrowalk.registry import REGISTRY

SWING_LEG_TARGET_SIZE = 9


@dataclasses.dataclass
class PdTracking:
    """Constant-gain PD on every joint with SIMBICON root control through the hips."""

    reference: str = ""
    """Reference controller file holding the gains; empty = the scenario's first ``controllers`` entry. Default empty."""
    gain_scale: float = 1.0
    """Multiplies every kp and kd [-] (1 = the reference's gains). Default 1."""
    min_contact_force: float = 5.0
    """Below this total vertical foot force the root is not controlled [N]. Default 5."""
    yaw_grip: float = 0.02
    """While the stance sole is rolled onto its heel or its front (the other half carries less
    than ``grip_share`` of the load), the stance hip's yaw torque is bounded by yaw_grip x the
    stance foot's vertical force [m]; 0 = no bound (docs/PARAMETERS.md). Default 0.02."""
    yaw_grip_flat: float = 0.06
    """The same bound while heel and front both carry load and the stance foot spins faster than
    ``grip_spin_rate`` [m]; 0 = no bound (docs/PARAMETERS.md). Default 0.06."""
    grip_spin_rate: float = 0.5
    """Vertical angular speed of the stance foot above which it counts as spinning, so that
    ``yaw_grip_flat`` applies [rad/s]; 0 = whenever the foot is flat. Default 0.5."""
    grip_share: float = 0.15
    """Share of the stance foot's load that heel and front must each carry to count as flat [-]. Default 0.15."""
    yaw_excess_to_swing_hip: bool = False
    """The swing hip applies the part of the stance hip's yaw torque that ``yaw_grip`` and
    ``yaw_grip_flat`` take away, so the pelvis gets its whole make-up torque (docs/PARAMETERS.md). Default false."""
    swing_twist_excess_bound: float = math.inf
    """With ``yaw_excess_to_swing_hip``: no excess goes to the swing hip while the magnitude of its twist
    coordinate is at or above this and the excess would twist it further (docs/PARAMETERS.md) [rad].
    Default inf (no bound)."""
    shallow_swing_twist_excess_bound: float = math.inf
    """Replaces ``swing_twist_excess_bound`` while buoyancy leaves at least ``shallow_weight_share``
    of the weight on the legs (dry: always; docs/PARAMETERS.md) [rad]. Default inf (off)."""
    shallow_weight_share: float = 0.85
    """Weight share w = 1 - B / (M g) at and above which ``shallow_swing_twist_excess_bound``
    applies [-]. Default 0.85."""
    stance_foot_yaw_damping: float = 0.0
    """Added to the stance hip's yaw torque: minus this times the stance foot's vertical angular
    velocity [N m s/rad]; 0 = off (docs/PARAMETERS.md). Default 0."""
    stance_knee_weight_exponent: float = 0.0
    """p in the stance knee's gain w^p, w the share of the weight left after buoyancy [-]; 0 = the
    reference's gain at every depth (docs/PARAMETERS.md). Default 0."""
    stance_knee_full_weight_share: float = 1.0
    """Weight share w at and above which the stance knee keeps its full gain; below it the gain is
    (w / this)^p [-], so shallow water leaves the knee alone; 1 gives w^p (docs/PARAMETERS.md). Default 1."""
    stance_knee_rise_damping: float = 0.0
    """c in the torque c max(0, v_z) that bends the loaded stance knee while the COM rises at v_z, so
    a knee landing bent does not throw the body off the stance foot [N m s/m]; 0 = off
    (docs/PARAMETERS.md). Default 0."""


class PdTrackingSystem(ConnectedInputs, LeafSystem):
    """Joint targets -> PD torques (generalized forces, size nv).

    .. pydrake_system::

        name: PdTracking
        input_ports:
        - sensors
        - gait_phase
        - joint_targets
        - swing_leg_targets (optional)
        - buoyancy_force (optional)
        output_ports:
        - pd_torque
    """

    optional_inputs = frozenset({"swing_leg_targets", "buoyancy_force"})

    def __init__(self, plant, model, config: PdTracking, gains: dict[str, Gains], skeleton: Skeleton | None = None) -> None:
        super().__init__()
        sk = self.skeleton = skeleton or Skeleton(plant, model)
        self._cfg = config
        s = config.gain_scale
        self._kp = np.array([gains[n].kp for n in sk.joint_names]) * s
        self._kd = np.array([gains[n].kd for n in sk.joint_names]) * s
        self._scale = np.array([gains[n].scale for n in sk.joint_names], float)
        root = gains["root"]
        self._root_kp, self._root_kd, self._root_scale = root.kp * s, root.kd * s, np.asarray(root.scale, float)
        self._hips = np.array([sk.j("l_hip"), sk.j("r_hip")], dtype=int)
        self._feet = np.array([sk.body_index["l_foot"], sk.body_index["r_foot"]], dtype=int)
        self._knees = np.array([sk.j("l_knee"), sk.j("r_knee")], dtype=int)
        self._hip_dofs = np.array([np.flatnonzero(sk.dof_joint == h) for h in self._hips])
        self._knee_dofs = np.array([np.flatnonzero(sk.dof_joint == k) for k in self._knees])
        self._no_swing = np.zeros(SWING_LEG_TARGET_SIZE)
        self._sl = SensorLayout(sk.n_bodies)
        self._tl = JointTargetLayout(sk.n_dofs, sk.n_joints)
        self._sensors = self.DeclareVectorInputPort("sensors", self._sl.size)
        self._phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
        self._targets = self.DeclareVectorInputPort("joint_targets", self._tl.size)
        self._swing = self.DeclareVectorInputPort("swing_leg_targets", SWING_LEG_TARGET_SIZE)
        self._buoyancy = self.DeclareVectorInputPort("buoyancy_force", 3 * sk.n_bodies)
        self._weight = sk.total_mass * GRAVITY
        self._knee_v = np.array([model.velocity_slice(name).start for name in ("l_knee", "r_knee")], dtype=int)
        self._uses_weight = config.stance_knee_weight_exponent != 0.0 or math.isfinite(config.shallow_swing_twist_excess_bound)
        self._no_buoyancy = np.zeros(3 * sk.n_bodies)
        # ``pd_generalized_forces``'s weight_params.
        self._weight_params = np.array(
            [
                self._weight, config.stance_knee_weight_exponent, config.stance_knee_full_weight_share,
                config.shallow_swing_twist_excess_bound, config.shallow_weight_share, config.swing_twist_excess_bound,
                config.stance_knee_rise_damping,
            ],
            dtype=float,
        )  # fmt: skip
        self._tau = np.empty((sk.n_joints, 3))
        self._nv = sk.nv
        # ``pd_joint_torques``'s ``fixed``: the tree, gains and grip settings.
        c = config
        self._fixed = (
            sk.parent, sk.child, sk.joint_code, sk.dof_offset, sk.R_PF, sk.joint_axis, sk.dof_joint, sk.dof_body, sk.dof_axis,
            self._kp, self._kd, self._scale, self._root_kp, self._root_kd, self._root_scale, sk.root_body, sk.root_children,
            self._hips, self._hip_dofs, self._knees, self._knee_dofs,
            c.min_contact_force, c.yaw_grip, c.yaw_grip_flat, c.grip_share, self._feet, c.grip_spin_rate,
            c.yaw_excess_to_swing_hip, c.stance_foot_yaw_damping,
        )  # fmt: skip
        # What ``pd_generalized_forces`` takes after the inputs, but for ``out``: fixed at construction.
        self._kernel_constants = (self._weight_params, self._knee_v, *self._fixed, self._tau)
        self.DeclareVectorOutputPort(
            "pd_torque",
            sk.nv,
            self._calc,
            prerequisites_of_calc={self._sensors.ticket(), self._phase.ticket(), self._targets.ticket(), self._swing.ticket(), self._buoyancy.ticket()},
        )

    def joint_torques(
        self, sensors: np.ndarray, gait_phase: np.ndarray, targets: np.ndarray, swing: np.ndarray | None, buoyancy: np.ndarray | None = None
    ) -> np.ndarray:
        """World-frame joint torques (14, 3) including the root make-up at the hips."""
        return self._joint_torques(
            self._sl.unpack(sensors), round(float(gait_phase[0])), targets, swing, *self._weight_settings(buoyancy)
        )

    def stance_knee_gain(self, buoyancy: np.ndarray | None) -> float:
        """min(1, w / w_full)^p (module docstring) for per-body buoyancy forces (3 nb, world) or None (dry)."""
        p = self._cfg.stance_knee_weight_exponent
        if buoyancy is None or p == 0.0:
            return 1.0
        return self._knee_gain_at(self.weight_share(buoyancy))

    def _knee_gain_at(self, share: float) -> float:
        p = self._cfg.stance_knee_weight_exponent
        return 1.0 if p == 0.0 else min(share / self._cfg.stance_knee_full_weight_share, 1.0) ** p

    def weight_share(self, buoyancy: np.ndarray | None) -> float:
        """w = 1 - B / (M g), clipped to [0, 1], for per-body buoyancy forces (3 nb, world); 1 for None (dry)."""
        if buoyancy is None:
            return 1.0
        lift = float(np.sum(np.asarray(buoyancy).reshape(-1, 3)[:, 2]))
        return min(max(1.0 - lift / self._weight, 0.0), 1.0)

    def twist_bound(self, buoyancy: np.ndarray | None) -> float:
        """The swing hip's twist bound for the hand-over: the shallow one where w >= ``shallow_weight_share``."""
        return self._twist_bound_at(self.weight_share(buoyancy))

    def _twist_bound_at(self, share: float) -> float:
        cfg = self._cfg
        if math.isfinite(cfg.shallow_swing_twist_excess_bound) and share >= cfg.shallow_weight_share:
            return cfg.shallow_swing_twist_excess_bound
        return cfg.swing_twist_excess_bound

    def _weight_settings(self, buoyancy: np.ndarray | None) -> tuple[float, float]:
        """(stance knee gain, swing twist bound) from one sum of the buoyancy (dry: w = 1)."""
        share = self.weight_share(buoyancy)
        return self._knee_gain_at(share), self._twist_bound_at(share)

    def _joint_torques(
        self, sv, stance: int, targets: np.ndarray, swing: np.ndarray | None, knee_gain: float = 1.0, twist_bound: float | None = None
    ) -> np.ndarray:
        tau = np.empty((self.skeleton.n_joints, 3))
        pd_joint_torques(
            sv.R, sv.w, sv.foot_force, sv.heel_toe_force, targets, self._no_swing if swing is None else swing, stance, self._fixed,
            knee_gain, self._cfg.swing_twist_excess_bound if twist_bound is None else twist_bound, tau,
        )  # fmt: skip
        return tau

    def _calc(self, context: Context, output: BasicVector) -> None:
        swing = self._swing.Eval(context) if self.has_input(self._swing, context) else self._no_swing
        weighed = self._uses_weight and self.has_input(self._buoyancy, context)
        buoyancy = self._buoyancy.Eval(context) if weighed else self._no_buoyancy  # no pull on the liquid block when off
        out = output.get_mutable_value()
        out.fill(0.0)
        pd_generalized_forces(
            self._sensors.Eval(context), self._sl.n, self._phase.Eval(context), self._targets.Eval(context), swing, buoyancy, weighed,
            *self._kernel_constants, out,
        )  # fmt: skip


@njit
def pairwise_sum(a: np.ndarray, start: int, n: int, stride: int) -> float:
    """The sum of a[start + i stride], i < n, in numpy's order for a reduction of up to 128
    elements (eight partial sums, then the rest one by one), so that it equals ``np.sum`` to the bit."""
    if n < 8:
        res = 0.0
        for i in range(n):
            res += a[start + i * stride]
        return res
    r = np.empty(8)
    for j in range(8):
        r[j] = a[start + j * stride]
    i = 8
    while i < n - n % 8:
        for j in range(8):
            r[j] += a[start + (i + j) * stride]
        i += 8
    res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))
    while i < n:
        res += a[start + i * stride]
        i += 1
    return res


@njit
def pd_generalized_forces(
    sensors: np.ndarray,
    n: int,
    gait_phase: np.ndarray,
    targets: np.ndarray,
    swing: np.ndarray,
    buoyancy: np.ndarray,
    weighed: bool,
    weight_params: np.ndarray,
    knee_v: np.ndarray,
    parent: np.ndarray,
    child: np.ndarray,
    code: np.ndarray,
    offset: np.ndarray,
    R_PF: np.ndarray,
    joint_axis: np.ndarray,
    dof_joint: np.ndarray,
    dof_body: np.ndarray,
    dof_axis: np.ndarray,
    kp: np.ndarray,
    kd: np.ndarray,
    scale: np.ndarray,
    root_kp: float,
    root_kd: float,
    root_scale: np.ndarray,
    pelvis: int,
    root_children: np.ndarray,
    hips: np.ndarray,
    hip_dofs: np.ndarray,
    knees: np.ndarray,
    knee_dofs: np.ndarray,
    min_contact_force: float,
    yaw_grip: float,
    yaw_grip_flat: float,
    grip_share: float,
    feet: np.ndarray,
    grip_spin_rate: float,
    excess_to_swing: bool,
    foot_yaw_damping: float,
    tau: np.ndarray,
    out: np.ndarray,
) -> None:
    """``out`` (nv, zeroed) = the ``pd_torque`` of ``PdTrackingSystem`` from the ``sensors`` vector of n
    bodies: ``pd_joint_torques`` into ``tau`` with the stance knee gain and the swing twist bound of
    the weight share (from the per-body ``buoyancy`` when ``weighed``, else w = 1), their generalized
    forces, and the stance knee's rise damping. ``weight_params`` = M g, p, w_full, the shallow twist
    bound, the shallow weight share, the twist bound, the rise damping c; ``knee_v`` the knees' velocity indices."""
    R = sensors[: 9 * n].reshape(n, 3, 3)
    w = sensors[12 * n : 15 * n].reshape(n, 3)
    o = 18 * n
    foot_force, heel_toe_force = sensors[o + 6 : o + 8], sensors[o + 8 : o + 12]
    stance = round(gait_phase[0])
    share = 1.0
    if weighed:
        share = 1.0 - (0.0 + pairwise_sum(buoyancy, 2, buoyancy.shape[0] // 3, 3)) / weight_params[0]
        share = 0.0 if 0.0 > share else share  # max(share, 0.0), then min(share, 1.0), as Python's
        share = 1.0 if 1.0 < share else share
    p = weight_params[1]
    knee_gain = 1.0
    if p != 0.0:
        ratio = share / weight_params[2]
        knee_gain = (1.0 if 1.0 < ratio else ratio) ** p
    shallow = math.isfinite(weight_params[3]) and share >= weight_params[4]
    twist_bound = weight_params[3] if shallow else weight_params[5]
    fixed = (
        parent, child, code, offset, R_PF, joint_axis, dof_joint, dof_body, dof_axis, kp, kd, scale, root_kp, root_kd, root_scale,
        pelvis, root_children, hips, hip_dofs, knees, knee_dofs, min_contact_force, yaw_grip, yaw_grip_flat, grip_share, feet,
        grip_spin_rate, excess_to_swing, foot_yaw_damping,
    )  # fmt: skip
    pd_joint_torques(R, w, foot_force, heel_toe_force, targets, swing, stance, fixed, knee_gain, twist_bound, tau)
    torque_to_generalized_kernel(R, tau, dof_body, dof_axis, dof_joint, out[6:])
    c = weight_params[6]
    if c > 0 and foot_force[stance] > min_contact_force:
        vz = sensors[o + 5]
        out[knee_v[stance]] += c * (0.0 if 0.0 > vz else vz)


@njit
def pd_joint_torques(
    R: np.ndarray,
    w: np.ndarray,
    foot_force: np.ndarray,
    heel_toe_force: np.ndarray,
    targets: np.ndarray,
    swing: np.ndarray,
    stance: int,
    fixed: tuple,
    stance_knee_gain: float,
    twist_bound: float,
    tau: np.ndarray,
) -> None:
    """``tau`` (n_joints, 3): the PD torques of ``PdTrackingSystem`` (module docstring) in world; ``fixed``
    holds the block's tree, gains and grip settings (``PdTrackingSystem._fixed``)."""
    (
        parent, child, code, offset, R_PF, joint_axis, dof_joint, dof_body, dof_axis,
        kp, kd, scale, root_kp, root_kd, root_scale, pelvis, root_children, hips, hip_dofs, knees, knee_dofs,
        min_contact_force, yaw_grip, yaw_grip_flat, grip_share, feet, grip_spin_rate, excess_to_swing, foot_yaw_damping,
    ) = fixed
    n_joints, n_dofs = parent.shape[0], dof_joint.shape[0]
    o_char, o_strength, o_active, o_root = 2 * n_dofs, 2 * n_dofs + n_joints, 2 * n_dofs + 2 * n_joints, 2 * n_dofs + 3 * n_joints
    q_d = targets[:n_dofs].copy()
    v_d = targets[n_dofs : 2 * n_dofs].copy()
    character = targets[o_char : o_char + n_joints].copy()
    if swing[0] > 0.5:
        side = 1 - stance
        for a in range(3):
            q_d[hip_dofs[side, a]] = swing[1 + a]
            v_d[hip_dofs[side, a]] = swing[5 + a]
        q_d[knee_dofs[side, 0]] = swing[4]
        v_d[knee_dofs[side, 0]] = swing[8]
        character[hips[side]] = 0.0
        character[knees[side]] = 0.0
    R_rel = np.empty((n_joints, 3, 3))
    q_to_rotations_kernel(q_d, code, offset, R_PF, joint_axis, R_rel)
    # Desired relative angular velocity of each joint: sum over its DOFs of (world axis) x v_d.
    w_rel_d = np.zeros((n_joints, 3))
    for k in range(n_dofs):
        b, j = dof_body[k], dof_joint[k]
        for a in range(3):
            axis = R[b, a, 0] * dof_axis[k, 0] + R[b, a, 1] * dof_axis[k, 1] + R[b, a, 2] * dof_axis[k, 2]
            w_rel_d[j, a] += axis * v_d[k]
    R_D = np.empty((3, 3))
    E = np.empty((3, 3))
    err = np.empty(3)
    t_world = np.empty(3)
    t_child = np.empty(3)
    for j in range(n_joints):
        P, C = parent[j], child[j]
        matmul3(R[P], R_rel[j], R_D)
        matmul3_nt(R_D, R[C], E)
        rotation_log3(E, err)
        for a in range(3):
            w_ref = 0.0 if character[j] > 0.5 else w[P, a] + w_rel_d[j, a]
            t_world[a] = kp[j] * err[a] - kd[j] * (w[C, a] - w_ref)
        for a in range(3):
            t_child[a] = (R[C, 0, a] * t_world[0] + R[C, 1, a] * t_world[1] + R[C, 2, a] * t_world[2]) * scale[j, a]
        gain = targets[o_strength + j] * targets[o_active + j]
        if j == knees[stance]:
            gain *= stance_knee_gain
        for a in range(3):
            tau[j, a] = (R[C, a, 0] * t_child[0] + R[C, a, 1] * t_child[1] + R[C, a, 2] * t_child[2]) * gain
    # Root: the torque the pelvis should feel, made up by the two hips.
    R_pel = R[pelvis]
    R_root = targets[o_root : o_root + 9].reshape(3, 3)
    matmul3_nt(R_root, R_pel, E)
    e_root = np.empty(3)
    rotation_log3(E, e_root)
    for a in range(3):
        t_world[a] = root_kp * e_root[a] - root_kd * w[pelvis, a]
    for a in range(3):
        t_child[a] = root_scale[a] * (R_pel[0, a] * t_world[0] + R_pel[1, a] * t_world[1] + R_pel[2, a] * t_world[2])
    t_root = np.empty(3)
    for a in range(3):
        t_root[a] = R_pel[a, 0] * t_child[0] + R_pel[a, 1] * t_child[1] + R_pel[a, 2] * t_child[2]
    total = foot_force[0] + foot_force[1]
    stance_hip, swing_hip = hips[stance], hips[1 - stance]
    tau[stance_hip] = 0.0
    if total > min_contact_force:
        ratio = min(max(foot_force[stance] / total, 0.0), 1.0)
        for a in range(3):
            acc = 0.0
            for j in root_children:
                acc += tau[j, a]
            makeup = -acc - t_root[a]
            tau[stance_hip, a] = ratio * makeup
            tau[swing_hip, a] = tau[swing_hip, a] + (1.0 - ratio) * makeup
    if yaw_grip > 0 or yaw_grip_flat > 0:
        # Vertical torque reaches the sole through the stance leg (knee and ankle axes are
        # horizontal): bound it to what the sole's friction can hold.
        twist = tau[stance_hip, 2]
        load = max(foot_force[stance], 0.0)
        heel, front = heel_toe_force[2 * stance], heel_toe_force[2 * stance + 1]
        if min(heel, front) > grip_share * load:
            grip = yaw_grip_flat if abs(w[feet[stance], 2]) > grip_spin_rate else 0.0
        else:
            grip = yaw_grip
        bound = grip * load
        if grip > 0 and abs(twist) > bound:
            excess = twist - np.sign(twist) * bound
            tau[stance_hip, 2] = tau[stance_hip, 2] - excess
            if excess_to_swing and total > min_contact_force:
                twist = hip_twist(R[parent[swing_hip]], R[child[swing_hip]], R_PF[swing_hip]) if twist_bound < np.inf else 0.0
                if not (abs(twist) >= twist_bound and excess * twist > 0):
                    tau[swing_hip, 2] = tau[swing_hip, 2] + excess
    if foot_yaw_damping > 0:
        tau[stance_hip, 2] = tau[stance_hip, 2] - foot_yaw_damping * w[feet[stance], 2]


@njit
def hip_twist(R_P: np.ndarray, R_C: np.ndarray, F: np.ndarray) -> float:
    """The ball joint's yaw (twist) coordinate for parent and child rotations R_P, R_C and joint frame F:
    R_FM = F^T R_P^T R_C F = Rz(yaw) Ry(pitch) Rx(roll), so yaw = atan2(R_FM[1, 0], R_FM[0, 0])."""
    R_rel = np.empty((3, 3))
    matmul3_tn(R_P, R_C, R_rel)
    m10, m00 = 0.0, 0.0
    for r in range(3):
        for c in range(3):
            m10 += F[r, 1] * R_rel[r, c] * F[c, 0]
            m00 += F[r, 0] * R_rel[r, c] * F[c, 0]
    return math.atan2(m10, m00)


PD_TRACKING_RANGES = {
    "gain_scale": (1e-3, 100.0),
    "min_contact_force": (0.0, 1e4),
    "yaw_grip": (0.0, 1.0),
    "yaw_grip_flat": (0.0, 1.0),
    "grip_share": (0.0, 1.0),
    "grip_spin_rate": (0.0, 100.0),
    "stance_foot_yaw_damping": (0.0, 1000.0),
    "stance_knee_weight_exponent": (0.0, 10.0),
    "stance_knee_full_weight_share": (0.05, 1.0),
    "shallow_weight_share": (0.0, 1.0),
    "stance_knee_rise_damping": (0.0, 1e4),
}
"""Allowed range of each numeric field (units as documented on the field)."""


def make_pd_tracking(config: PdTracking, ctx: BuildContext) -> PdTrackingSystem:
    for key, (lo, hi) in PD_TRACKING_RANGES.items():
        value = getattr(config, key)
        if not (math.isfinite(value) and lo <= value <= hi):
            raise ConfigError(f"{ctx.source}: blocks.{ctx.slot}.{key}: {value!r}; allowed: {lo:g} to {hi:g}")
    if not config.swing_twist_excess_bound > 0:
        raise ConfigError(f"{ctx.source}: blocks.{ctx.slot}.swing_twist_excess_bound: {config.swing_twist_excess_bound!r}; allowed: > 0 rad (.inf: no bound)")
    if not config.shallow_swing_twist_excess_bound > 0:
        raise ConfigError(
            f"{ctx.source}: blocks.{ctx.slot}.shallow_swing_twist_excess_bound: {config.shallow_swing_twist_excess_bound!r}; allowed: > 0 rad (.inf: off)"
        )
    ref = scenario_reference(ctx, override=config.reference)
    CompiledReference(ref)
    return PdTrackingSystem(ctx.plant, ctx.model, config, ref.gains, skeleton=ctx.skeleton)


REGISTRY.add(PdTracking, make_pd_tracking)
