"""``!LearnedVelocityTuner``: the paper's velocity tuning (5.4): two chains, mass-weighted J^T, learned curves, recovery.

A virtual force at the COM controls the speed, as in Coros 2010 (``!VirtualForce``), with
the paper's three changes:

1. *Two chains.* Chain 1 runs from the pelvis to the stance foot (stance ankle, knee and
   hip; bodies stance shank, thigh and pelvis), chain 2 is the pelvis-torso joint alone
   (body: torso). The head and arms are not used.
2. *Mass-weighted Jacobian* J^T_n(p) = (1/M) sum_{0<i<=n} (P_i - P_{i-1}) M_i. Written per
   joint j of a chain that is the lever r_j = (1/M) sum_{i moved by j} M_i (c_i - p_j)
   (c_i body COMs, p_j the joint centre, M the mass of all four bodies): tau_j = r_j x F
   (on the torso for the back; -r_j x F on the foot-side child for the stance-leg joints),
   i.e. exactly the Jacobian transpose of the chains' mass-weighted COM point
   (1/M) sum M_i c_i with the stance foot fixed (tested by finite differences).
3. *Learned intra-step target velocity.* Per axis (sagittal, coronal in the stance-mirrored
   character frame, so that both stances share one curve) a curve of ``key_points`` (paper:
   k = 11) values at uniformly spaced phases, Catmull-Rom in between; the target velocity at
   phase phi is curve(phi) + K_off. The coronal curve holds the velocity *relative to the
   mirrored coronal target* (its target velocity is curve(phi) + K_off + V_d, mirrored): the
   sway pattern is mirror-symmetric, a sideways walk is not, so a curve of absolute values
   shared by both stances was pulled to +V_d and -V_d on alternate steps and a coronal target
   of 0.1 m/s set off recovery steps. (With V_d = 0 both forms are the same numbers.)
   During a step the COM velocity is recorded per key point
   (mean of the ticks nearest to each); at the step end, with f_obs the observed curve and
   Delta_avg = mean_i |f_obs(i) - f(i)| over the observed key points:
   - Delta_avg <= threshold: f(i) <- f(i) + clip(f_obs(i) - f(i), -Delta_avg, Delta_avg)
     (eq. 1: each move limited to Delta_avg so it converges without oscillation), and each
     coronal key point is then bounded to +-``max_coronal_curve`` (default unbounded). With
     ``sagittal_curve_shape_only`` the sagittal f_obs is the step's shape, f_obs(i) minus the
     mean of the observed key points (plus the step's mean target for an absolute curve), and
     the learned curve's mean is set back to that anchor: the mean error is K_off's alone. The
     force saturates at K_off's bound, so a curve that also learned the mean error after a slow
     step aimed the force below the target and held the walk there;
   - always: K_off <- K_off + (V_d - V_obs) K_evo (K_evo 1.0 sagittal, 0.2 coronal;
     V_d and V_obs the step's mean target and velocity, over the same ticks; coronal: the
     last stride's, in world terms, see ``coronal_offset_per_stride``), bounded where
     the force saturates (anti-windup);
   - Delta_avg > threshold (either axis): a recovery step (the ``recovery`` output is 1 for
     the next step: ``!ImmersedIpm`` then places the foot by the IPM for the whole step);
     after more than ``max_recovery_steps`` recovery steps in a row the curves are reset to
     the constant target (K_off 0) and learning starts again.

The force: a = kv (v_target(phi) - v) sagittal, kd (d_des - d) + kv (v_target(phi) - v) coronal
(d the COM relative to the stance foot and d_des from ``coronal_com_offset``, as ``!VirtualForce``), times the body mass and
bounded. The stance ankle's share is bounded (``max_ankle_roll``, ``max_ankle_pitch``) and
its toes-down push dropped while the heel carries less than ``min_heel_share`` of the
foot's load (found for ``!VirtualForce``: the sole otherwise rolls onto its toes and spins).

Outputs ``velocity_torque`` (generalized forces, nv), ``virtual_force`` (world, 3),
``recovery`` (1 during a recovery step: the name telemetry logs and counts) and
``learned_velocity_curves`` = [sagittal key points (k; relative to the target with
``sagittal_relative_to_target``), coronal key points relative to the target (k),
K_off sagittal, K_off coronal, Delta_avg sagittal, Delta_avg coronal]. All learning state
is Drake discrete state, updated on the gait_phase step event.
"""

import dataclasses
import math

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from hydrowalk._jit import njit
from hydrowalk.build_context import BuildContext
from hydrowalk.control.catmull_rom import catmull_rom_uniform
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import Skeleton, joint_positions_kernel, torque_to_generalized_kernel
from hydrowalk.errors import ConfigError
from hydrowalk.registry import REGISTRY


@dataclasses.dataclass
class LearnedVelocityTuner:
    """Virtual-force speed control with learned intra-step target velocities and recovery steps (paper 5.4)."""

    key_points: int = 11
    """Key points k of each learned velocity curve, uniformly spaced over phi in [0, 1] [-]. Default 11 (paper)."""
    k_evo_sagittal: float = 1.0
    """K_evo of the sagittal offset [-]. Default 1.0 (paper)."""
    k_evo_coronal: float = 0.2
    """K_evo of the coronal offset [-]. Default 0.2 (paper)."""
    recovery_threshold: float = 0.25
    """Delta_avg above this on the sagittal axis starts recovery steps [m/s]. Default 0.25."""
    coronal_recovery_threshold: float = 0.25
    """The same on the coronal axis [m/s]. Default 0.25."""
    sagittal_relative_to_target: bool = True
    """Hold the sagittal curve relative to the target speed, as the coronal one (target velocity
    V_d + curve(phi) + K_off), so a new target speed moves the whole curve at once; false is the
    paper's curve of absolute speeds (docs/PARAMETERS.md). Default true."""
    sagittal_curve_shape_only: bool = False
    """The sagittal curve learns only the step's shape (observed key points minus their mean), so the
    mean error goes to K_off alone and a slow step cannot wind the curve down; false: it learns the
    mean error too (docs/PARAMETERS.md). Default false."""
    coronal_offset_per_stride: bool = False
    """Hold the coronal K_off in world terms: update it at each step end from the mean error of the
    last two steps (a stride) and apply it with the stance's mirror sign; false updates it per step
    in the stance-mirrored frame (docs/PARAMETERS.md). Default false."""
    max_coronal_curve: float = math.inf
    """Bound of each coronal key point (relative to the target) after eq. (1) [m/s]; inf = no bound,
    the paper (docs/PARAMETERS.md). Default inf."""
    coronal_lean: float = 0.0
    """Constant coronal target velocity towards the swing side, added in the stance-mirrored frame (the
    force gets kv x lean x M towards the next foot's side) [m/s]; 0 = the paper (docs/PARAMETERS.md). Default 0."""
    max_recovery_steps: int = 5
    """More recovery steps in a row than this reset the curves to the constant target [-]. Default 5 (paper)."""
    max_offset: float = 0.5
    """Bound of each K_off [m/s]; it is also bounded to max force / (kv x mass) per axis, the offset at
    which the force saturates on its own (anti-windup: beyond it K_off would only wind up). Default 0.5."""
    kv_sagittal: float = 30.0
    """Sagittal speed gain [1/s]. Default 30 (Coros 2010)."""
    kv_coronal: float = 9.0
    """Coronal speed gain [1/s]. Default 9."""
    kd_coronal: float = 20.0
    """Coronal position gain on the COM offset from the stance foot [1/s^2]. Default 20."""
    coronal_com_offset: float = 0.0
    """Where the coronal position term wants the COM: this share of half the target step width
    from the stance foot towards the swing side [-] (as ``!VirtualForce``'s; 0 = over the stance
    foot; docs/PARAMETERS.md). Default 0."""
    max_sagittal: float = 60.0
    """Bound of the sagittal force [N]. Default 60."""
    max_coronal: float = 100.0
    """Bound of the coronal force [N]. Default 100."""
    max_ankle_roll: float = 20.0
    """Bound of the stance ankle's roll torque [N m]. Default 20."""
    max_ankle_pitch: float = 30.0
    """Bound of the stance ankle's pitch torque [N m]. Default 30."""
    min_heel_share: float = 0.2
    """Toes-down ankle push dropped while the heel carries less than this share of the foot's load [-]. Default 0.2."""
    toe_force: float = 10.0
    """Toe contact force above which the ankle may push in pitch [N]. Default 10."""
    back_reaction_at_hip: bool = True
    """The stance hip also makes up the back torque's reaction on the pelvis (as ``!VirtualForce``). Default true."""
    min_contact_force: float = 20.0
    """No virtual force while the stance foot carries less than this [N]. Default 20."""
    period: float = 1e-3
    """Update period of the learning state [s] (match GaitPhase). Default 1e-3."""


class StateLayout:
    """Slices of the tuner's discrete state for k key points."""

    def __init__(self, k: int) -> None:
        o = 0

        def take(n: int) -> slice:
            nonlocal o
            s = slice(o, o + n)
            o += n
            return s

        self.curves = take(2 * k)  # sagittal, coronal
        self.offset = take(2)
        self.bin_sum = take(2 * k)
        self.bin_count = take(k)
        self.step_sum = take(2)
        self.step_target_sum = take(2)
        self.step_count = o
        o += 1
        self.prev_coronal_error_sum = o  # the previous step's coronal error sum, world sign
        o += 1
        self.prev_count = o
        o += 1
        self.recovery = o
        o += 1
        self.recovery_count = o
        o += 1
        self.valid = o
        o += 1
        self.delta = take(2)
        self.size = o


def learn_step(curve: np.ndarray, observed: np.ndarray, seen: np.ndarray) -> tuple[np.ndarray, float]:
    """Eq. (1) on one curve: (new key points, Delta_avg) from the observed key points (``seen`` mask)."""
    if not np.any(seen):
        return curve.copy(), 0.0
    diff = observed[seen] - curve[seen]
    delta = float(np.mean(np.abs(diff)))
    out = curve.copy()
    out[seen] = curve[seen] + np.minimum(np.maximum(diff, -delta), delta)
    return out, delta


class LearnedVelocityTunerSystem(LeafSystem):
    """Learned velocity tuning through two mass-weighted chains.

    .. pydrake_system::

        name: LearnedVelocityTuner
        input_ports:
        - sensors
        - gait_phase
        - target
        output_ports:
        - velocity_torque
        - virtual_force
        - recovery
        - learned_velocity_curves
    """

    def __init__(self, plant, model, config: LearnedVelocityTuner, skeleton: Skeleton | None = None) -> None:
        super().__init__()
        sk = self.skeleton = skeleton or Skeleton(plant, model)
        self._cfg = config
        self._k = k = config.key_points
        self.state_layout = S = StateLayout(k)
        self._evo = np.array([config.k_evo_sagittal, config.k_evo_coronal])
        self._thr = np.array([config.recovery_threshold, config.coronal_recovery_threshold])
        kv = np.maximum(np.array([config.kv_sagittal, config.kv_coronal]), 1e-9)
        self._offset_bound = np.minimum(config.max_offset, np.array([config.max_sagittal, config.max_coronal]) / (kv * sk.total_mass))
        self._legs = []
        for side in ("l", "r"):
            ankle, knee, hip = sk.j(f"{side}_ankle"), sk.j(f"{side}_knee"), sk.j(f"{side}_hip")
            self._legs.append((ankle, knee, hip, sk.child[knee], sk.child[hip], sk.child[ankle]))
        self._leg_array = np.array(self._legs, dtype=np.int64)
        self._back = sk.j("pelvis_torso")
        self._torso = sk.child[self._back]
        self._pelvis = sk.root_body
        m = sk.masses
        self._M = float(m[[self._legs[0][3], self._legs[0][4], self._pelvis, self._torso]].sum())
        self._sl = SensorLayout(sk.n_bodies)
        self._feet = np.array([leg[5] for leg in self._legs], dtype=np.int64)
        # The force kernel's settings (``tuner_force``'s ``params``) and state offsets (curves, K_off, valid).
        self._force_params = np.array(
            [
                config.kv_sagittal, config.kv_coronal, config.kd_coronal, config.coronal_com_offset, config.max_sagittal,
                config.max_coronal, config.min_contact_force, sk.total_mass, config.coronal_lean,
                float(config.sagittal_relative_to_target), float(config.coronal_offset_per_stride),
            ]
        )  # fmt: skip
        self._state_offsets = np.array([S.curves.start, S.offset.start, S.valid], dtype=np.int64)
        self._ankle_params = np.array(
            [config.toe_force, config.min_heel_share, config.max_ankle_roll, config.max_ankle_pitch, float(config.back_reaction_at_hip)]
        )
        # ``velocity_joint_torques``'s fixed arrays and numbers: both legs, back joint, torso, pelvis, masses, M, ankle settings, tree.
        self._chains = (self._leg_array, self._back, self._torso, self._pelvis, sk.masses, self._M, self._ankle_params, sk.tree)
        self._F = np.zeros(3)
        self._joint_tau = np.zeros((sk.n_joints, 3))
        self._sensors = self.DeclareVectorInputPort("sensors", self._sl.size)
        self._phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
        self._target = self.DeclareVectorInputPort("target", 3)
        self.DeclareDiscreteState(np.zeros(S.size))
        self.DeclarePeriodicDiscreteUpdateEvent(config.period, 0.0, self._update)
        tickets = {self._sensors.ticket(), self._phase.ticket(), self._target.ticket(), self.xd_ticket()}
        self.DeclareVectorOutputPort("velocity_torque", sk.nv, self._calc_torque, prerequisites_of_calc=tickets)
        self.DeclareVectorOutputPort("virtual_force", 3, self._calc_force, prerequisites_of_calc=tickets)
        self.DeclareVectorOutputPort("recovery", 1, self._calc_recovery, prerequisites_of_calc={self.xd_ticket()})
        self.DeclareVectorOutputPort("learned_velocity_curves", 2 * k + 4, self._calc_curves, prerequisites_of_calc={self.xd_ticket()})

    # --- learning ----------------------------------------------------------------------
    def mirrored(self, sv, stance: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Heading rotation, COM velocity and COM - stance foot (sagittal, coronal), coronal mirrored for right stance."""
        c, s, v0, v1, d0, d1 = self._mirrored(sv, stance)
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]), np.array([v0, v1]), np.array([d0, d1])

    def _mirrored(self, sv, stance: int) -> tuple[float, float, float, float, float, float]:
        """``mirrored`` as floats: cos and sin of the heading, v (2) and d (2)."""
        R = sv.R[self._pelvis]
        yaw = math.atan2(R[1, 0], R[0, 0])
        c, s = math.cos(yaw), math.sin(yaw)
        vel, com, foot = sv.com_velocity.tolist(), sv.com.tolist(), sv.p[self._legs[stance][5]].tolist()
        dx, dy = com[0] - foot[0], com[1] - foot[1]
        sign = 1.0 if stance == 0 else -1.0
        # Rh^T x with Rh = Rz(yaw): [c x0 + s x1, -s x0 + c x1].
        return c, s, c * vel[0] + s * vel[1], sign * (-s * vel[0] + c * vel[1]), c * dx + s * dy, sign * (-s * dx + c * dy)

    @staticmethod
    def mirrored_target(target: np.ndarray, stance: int) -> np.ndarray:
        return np.array([target[0], (1.0 if stance == 0 else -1.0) * target[1]])

    def reset_curves(self, x: np.ndarray, target: np.ndarray) -> None:
        S, k = self.state_layout, self._k
        sagittal = 0.0 if self._cfg.sagittal_relative_to_target else float(target[0])
        x[S.curves] = np.concatenate([np.full(k, sagittal), np.zeros(k)])
        x[S.offset] = 0.0

    def end_of_step(self, x: np.ndarray, target: np.ndarray, stance: int) -> np.ndarray:
        """Eq. (1), the offsets and the recovery logic for the step that ran with ``stance``."""
        cfg, S, k = self._cfg, self.state_layout, self._k
        x = x.copy()
        counts = x[S.bin_count]
        seen = counts > 0
        # The bins hold velocities already relative to the target of their tick (see ``record``).
        observed = x[S.bin_sum].reshape(2, k) / np.where(seen, counts, 1.0)[None]
        curves = x[S.curves].reshape(2, k)
        new = np.empty_like(curves)
        deltas = np.zeros(2)
        n = x[S.step_count]
        shape_only = cfg.sagittal_curve_shape_only and bool(np.any(seen))
        anchor = 0.0 if cfg.sagittal_relative_to_target or n <= 0 else x[S.step_target_sum.start] / n
        if shape_only:
            observed[0] = observed[0] - observed[0][seen].mean() + anchor
        for a in range(2):
            new[a], deltas[a] = learn_step(curves[a], observed[a], seen)
        if shape_only:
            new[0] += anchor - new[0].mean()
        new[1] = np.clip(new[1], -cfg.max_coronal_curve, cfg.max_coronal_curve)
        if n > 0:
            error = (x[S.step_target_sum] - x[S.step_sum]) / n
            if cfg.coronal_offset_per_stride:
                world_sum = (1.0 if stance == 0 else -1.0) * (x[S.step_target_sum.start + 1] - x[S.step_sum.start + 1])
                # The first step has no stride yet: its coronal K_off waits for the second.
                error[1] = (world_sum + x[S.prev_coronal_error_sum]) / (n + x[S.prev_count]) if x[S.prev_count] > 0 else 0.0
                x[S.prev_coronal_error_sum] = world_sum
                x[S.prev_count] = n
            x[S.offset] = np.minimum(np.maximum(x[S.offset] + error * self._evo, -self._offset_bound), self._offset_bound)
        x[S.delta] = deltas
        if np.all(deltas <= self._thr):
            x[S.curves] = new.ravel()
            x[S.recovery] = 0.0
            x[S.recovery_count] = 0.0
        else:
            x[S.recovery] = 1.0
            x[S.recovery_count] += 1.0
            if x[S.recovery_count] > cfg.max_recovery_steps:
                self.reset_curves(x, target)
                x[S.recovery] = 0.0
                x[S.recovery_count] = 0.0
        x[S.bin_sum] = 0.0
        x[S.bin_count] = 0.0
        x[S.step_sum] = 0.0
        x[S.step_target_sum] = 0.0
        x[S.step_count] = 0.0
        return x

    def next_state(self, x: np.ndarray, sensors: np.ndarray, gait_phase: np.ndarray, target: np.ndarray) -> np.ndarray:
        S = self.state_layout
        stance = round(float(gait_phase[0]))
        if x[S.valid] < 0.5:
            x = np.zeros_like(x)
            self.reset_curves(x, target)
            x[S.valid] = 1.0
        elif gait_phase[3] > 0.5:
            x = self.end_of_step(x, target, 1 - stance)
        x = x.copy()
        S = self.state_layout
        tuner_record(
            x, sensors, self._sl.n, self._pelvis, self._feet[stance], stance, gait_phase[1], target, self._k,
            S.bin_sum.start, S.bin_count.start, S.step_sum.start, S.step_target_sum.start, S.step_count,
            self._cfg.sagittal_relative_to_target,
        )  # fmt: skip
        return x

    # --- force and torques -------------------------------------------------------------
    def target_velocity(self, x: np.ndarray, phi: float, target: np.ndarray, stance: int) -> np.ndarray:
        """Learned target velocity (mirrored frame) at ``phi``: curve(phi) + K_off (+ the mirrored coronal target)."""
        S, k = self.state_layout, self._k
        vd = self.mirrored_target(target, stance)
        if x[S.valid] < 0.5:
            return vd
        relative = np.array([vd[0] if self._cfg.sagittal_relative_to_target else 0.0, vd[1]])
        lean = np.array([0.0, -self._cfg.coronal_lean])
        return catmull_rom_uniform(x[S.curves].reshape(2, k), phi) + self._mirrored_offset(x, stance) + relative + lean

    def _mirrored_offset(self, x: np.ndarray, stance: int) -> np.ndarray:
        """K_off in the stance-mirrored frame (the coronal one is held in world terms per stride)."""
        offset = x[self.state_layout.offset].copy()
        if self._cfg.coronal_offset_per_stride and stance == 1:
            offset[1] = -offset[1]
        return offset

    def force(self, sv, gait_phase: np.ndarray, target: np.ndarray, x: np.ndarray) -> np.ndarray:
        """The virtual force (world, 3) for sensors ``sv`` (``SensorView``), gait phase, target and state ``x``."""
        F = np.zeros(3)
        tuner_force(
            self._sl.pack(sv), self._sl.n, gait_phase, target, x, self._pelvis, self._feet, self._force_params, self._k, self._state_offsets, F
        )  # fmt: skip
        return F

    def _target_velocity(self, x: np.ndarray, phi: float, target: np.ndarray, stance: int) -> tuple[float, float]:
        """``target_velocity`` as two floats (both curves evaluated on floats, in ``learned_target_velocity``)."""
        return learned_target_velocity(x, float(phi), target, stance, self._k, self._state_offsets, self._force_params)

    def levers(self, sv, stance: int) -> tuple[np.ndarray, np.ndarray]:
        """Mass-weighted levers r_j (world) of chain 1 (ankle, knee, hip) and chain 2 (back)."""
        sk = self.skeleton
        ankle, knee, hip, shank, thigh, _ = self._legs[stance]
        m = sk.masses
        pj = sk.joint_positions_world(sv.R, sv.p)
        chain = np.array([shank, thigh, self._pelvis])
        mp = m[chain][:, None] * sv.p[chain]
        cum = np.cumsum(mp[::-1], axis=0)[::-1]  # bodies moved by ankle (all), knee (thigh, pelvis), hip (pelvis)
        mass = np.cumsum(m[chain][::-1])[::-1]
        r1 = (cum - mass[:, None] * pj[[ankle, knee, hip]]) / self._M
        r2 = m[self._torso] * (sv.p[self._torso] - pj[self._back]) / self._M
        return r1, r2

    def joint_torques(self, sv, gait_phase: np.ndarray, F: np.ndarray) -> np.ndarray:
        stance = round(float(gait_phase[0]))
        tau = np.zeros((self.skeleton.n_joints, 3))
        if not (F[0] != 0.0 or F[1] != 0.0 or F[2] != 0.0):
            return tau
        velocity_joint_torques(
            sv.R, sv.p, sv.w, sv.foot_force, sv.heel_toe_force, np.ascontiguousarray(F, dtype=float), stance, float(gait_phase[1]),
            self._chains, tau,
        )  # fmt: skip
        return tau

    # --- Drake callbacks ---------------------------------------------------------------
    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        x = context.get_discrete_state(0).get_value()
        discrete_state.set_value(0, self.next_state(x, self._sensors.Eval(context), self._phase.Eval(context), self._target.Eval(context)))

    def warm_up(self, context: Context) -> None:
        """Load the update's kernel (``tuner_record``) and the torques' (``tuner_torques``, run only
        for a nonzero force) on scratch copies, so that their first use does not fall inside a run's
        timed loop; the state and the outputs are left as they are."""
        sensors, gp = self._sensors.Eval(context), self._phase.Eval(context)
        self.next_state(context.get_discrete_state(0).get_value().copy(), sensors, gp, self._target.Eval(context))
        tuner_torques(sensors, self._sl.n, np.ones(3), gp, self._chains, np.zeros_like(self._joint_tau), np.zeros(self.skeleton.nv)[6:])

    def _calc_torque(self, context: Context, output: BasicVector) -> None:
        out = output.get_mutable_value()
        out.fill(0.0)
        tau = self._joint_tau
        tau[:] = 0.0
        sensors, gp, F = self._sensors.Eval(context), self._phase.Eval(context), self._F
        x = context.get_discrete_state(0).get_value()
        tuner_force(
            sensors, self._sl.n, gp, self._target.Eval(context), x, self._pelvis, self._feet, self._force_params, self._k, self._state_offsets, F
        )  # fmt: skip
        if F[0] != 0.0 or F[1] != 0.0 or F[2] != 0.0:
            tuner_torques(sensors, self._sl.n, F, gp, self._chains, tau, out[6:])

    def _calc_force(self, context: Context, output: BasicVector) -> None:
        F = self._F
        tuner_force(
            self._sensors.Eval(context), self._sl.n, self._phase.Eval(context), self._target.Eval(context), context.get_discrete_state(0).get_value(),
            self._pelvis, self._feet, self._force_params, self._k, self._state_offsets, F,
        )  # fmt: skip
        output.SetFromVector(F)

    def _calc_recovery(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector([context.get_discrete_state(0).get_value()[self.state_layout.recovery]])

    def _calc_curves(self, context: Context, output: BasicVector) -> None:
        x = context.get_discrete_state(0).get_value()
        S = self.state_layout
        output.SetFromVector(np.concatenate([x[S.curves], x[S.offset], x[S.delta]]))


@njit
def velocity_joint_torques(
    R: np.ndarray,
    p: np.ndarray,
    w: np.ndarray,
    foot_force: np.ndarray,
    heel_toe_force: np.ndarray,
    F: np.ndarray,
    stance: int,
    phi: float,
    chains: tuple,
    tau: np.ndarray,
) -> None:
    """``tau`` (n_joints, 3, zeroed): ``LearnedVelocityTunerSystem.joint_torques`` for the virtual force F.
    ``chains`` = ``legs`` (2, 6) both legs' (ankle, knee, hip, shank, thigh, foot), back joint, torso,
    pelvis, masses, M, ``ankle`` = toe force, min heel share, max ankle roll, max ankle pitch, back
    reaction at the hip (1/0), ``Skeleton.tree``."""
    legs, back, torso, pelvis, masses, M, ankle_params, tree = chains
    parent, pos_in_parent = tree[0], tree[1]
    toe_force, min_heel_share, max_ankle_roll, max_ankle_pitch = ankle_params[0], ankle_params[1], ankle_params[2], ankle_params[3]
    back_reaction_at_hip = ankle_params[4] > 0.5
    leg = legs[stance]
    ankle, knee, hip, shank, thigh, foot = leg[0], leg[1], leg[2], leg[3], leg[4], leg[5]
    pj = np.empty((parent.shape[0], 3))
    joint_positions_kernel(R, p, parent, pos_in_parent, pj)
    # Chain 1 levers (``levers``): the ankle moves shank, thigh and pelvis, the knee thigh and pelvis, the hip the pelvis.
    joints = (ankle, knee, hip)
    t1 = np.zeros((3, 3))
    cum = np.zeros(3)
    mass = 0.0
    for i, b in ((2, pelvis), (1, thigh), (0, shank)):
        mass += masses[b]
        for a in range(3):
            cum[a] += masses[b] * p[b, a]
        j = joints[i]
        r0 = (cum[0] - mass * pj[j, 0]) / M
        r1 = (cum[1] - mass * pj[j, 1]) / M
        r2 = (cum[2] - mass * pj[j, 2]) / M
        t1[i, 0] = -(r1 * F[2] - r2 * F[1])
        t1[i, 1] = -(r2 * F[0] - r0 * F[2])
        t1[i, 2] = -(r0 * F[1] - r1 * F[0])
    # The stance ankle's share, filtered as ``!VirtualForce`` does (Cartwheel-3d's IKVMC):
    # pitch only while the toes touch, 0.2 < phi < 0.8 and the foot is not pitching fast;
    # roll not against the foot's roll rate and not while it rolls fast.
    R_f = R[foot]
    local = np.empty(3)
    w_local = np.empty(3)
    for a in range(3):
        local[a] = R_f[0, a] * t1[0, 0] + R_f[1, a] * t1[0, 1] + R_f[2, a] * t1[0, 2]
        w_local[a] = R_f[0, a] * w[foot, 0] + R_f[1, a] * w[foot, 1] + R_f[2, a] * w[foot, 2]
    toe = heel_toe_force[2 * stance + 1] > toe_force
    if not toe or phi < 0.2 or phi > 0.8 or abs(w_local[1]) > 1.0:
        local[1] = 0.0
    if (w_local[0] < -0.2 and local[0] > 0) or (w_local[0] > 0.2 and local[0] < 0) or abs(w_local[0]) > 1.0:
        local[0] = 0.0
    heel = heel_toe_force[2 * stance]
    if local[1] > 0 and heel < min_heel_share * max(foot_force[stance], 1e-9):
        local[1] = 0.0
    local[0] = min(max(local[0], -max_ankle_roll), max_ankle_roll)
    local[1] = min(max(local[1], -max_ankle_pitch), max_ankle_pitch)
    mt = masses[torso]
    r0 = mt * (p[torso, 0] - pj[back, 0]) / M
    r1 = mt * (p[torso, 1] - pj[back, 1]) / M
    r2 = mt * (p[torso, 2] - pj[back, 2]) / M
    for a in range(3):
        tau[ankle, a] = R_f[a, 0] * local[0] + R_f[a, 1] * local[1] + R_f[a, 2] * local[2]
        tau[knee, a] = t1[1, a]
        tau[hip, a] = t1[2, a]
    tau[back, 0] = r1 * F[2] - r2 * F[1]
    tau[back, 1] = r2 * F[0] - r0 * F[2]
    tau[back, 2] = r0 * F[1] - r1 * F[0]
    if back_reaction_at_hip:
        for a in range(3):
            tau[hip, a] -= tau[back, a]


@njit
def learned_target_velocity(
    x: np.ndarray, phi: float, target: np.ndarray, stance: int, k: int, offsets: np.ndarray, params: np.ndarray
) -> tuple[float, float]:
    """The learned target velocity (sagittal, coronal; stance-mirrored frame) at ``phi``: the state's
    curves (Catmull-Rom on k uniform key points) + K_off + the target (module docstring). ``offsets``
    = state offsets of the curves, K_off and the valid flag; ``params`` as ``tuner_force``'s."""
    coronal = (1.0 if stance == 0 else -1.0) * target[1]
    if x[offsets[2]] < 0.5:
        return target[0], coronal
    u = (0.0 if phi < 0.0 else 1.0 if phi > 1.0 else phi) * (k - 1)
    i = min(int(u), k - 2)
    s = u - i
    value = np.empty(2)
    for a in range(2):
        row = offsets[0] + a * k
        p0, p1, p2, p3 = x[row + max(i - 1, 0)], x[row + i], x[row + i + 1], x[row + min(i + 2, k - 1)]
        m1, m2 = 0.5 * (p2 - p0), 0.5 * (p3 - p1)
        c2, c3 = -3 * p1 - 2 * m1 + 3 * p2 - m2, 2 * p1 + m1 - 2 * p2 + m2
        value[a] = p1 + s * (m1 + s * (c2 + s * c3))
    sagittal = target[0] if params[9] > 0.5 else 0.0
    offset = x[offsets[1] + 1]
    coronal_offset = -offset if params[10] > 0.5 and stance == 1 else offset
    return value[0] + x[offsets[1]] + sagittal, value[1] + coronal_offset + coronal - params[8]


@njit
def tuner_record(
    x: np.ndarray,
    sensors: np.ndarray,
    n: int,
    pelvis: int,
    foot: int,
    stance: int,
    phi: float,
    target: np.ndarray,
    k: int,
    bin_sum: int,
    bin_count: int,
    step_sum: int,
    step_target_sum: int,
    step_count: int,
    relative: bool,
) -> None:
    """One tick's record in ``x`` (in place): this tick's COM velocity v in the stance-mirrored heading
    frame (``sensors`` of n bodies) added to its key point's bin, relative to this tick's mirrored target
    vd on the axes whose curve is relative, and v and vd added to the step's sums. Taking the target
    per tick, not at the step end, keeps a ramping target from reading as a lag
    (docs/CONTROL.md#step-integral-against-the-mean-target-of-the-step, the same fault in ``!VirtualForce``).
    The offsets are those of ``StateLayout``, ``relative`` the sagittal curve's ``sagittal_relative_to_target``."""
    yaw = math.atan2(sensors[9 * pelvis + 3], sensors[9 * pelvis])
    c, s = math.cos(yaw), math.sin(yaw)
    o = 18 * n
    vel0, vel1 = sensors[o + 3], sensors[o + 4]
    sign = 1.0 if stance == 0 else -1.0
    v0, v1 = c * vel0 + s * vel1, sign * (-s * vel0 + c * vel1)
    vd0, vd1 = target[0], sign * target[1]
    i = round((0.0 if phi < 0.0 else 1.0 if phi > 1.0 else phi) * (k - 1))
    x[bin_sum + i] += v0 - (vd0 if relative else 0.0)
    x[bin_sum + k + i] += v1 - vd1
    x[bin_count + i] += 1.0
    x[step_sum] += v0
    x[step_sum + 1] += v1
    x[step_target_sum] += vd0
    x[step_target_sum + 1] += vd1
    x[step_count] += 1.0


@njit
def tuner_force(
    sensors: np.ndarray,
    n: int,
    gait_phase: np.ndarray,
    target: np.ndarray,
    x: np.ndarray,
    pelvis: int,
    feet: np.ndarray,
    params: np.ndarray,
    k: int,
    offsets: np.ndarray,
    F: np.ndarray,
) -> None:
    """``F`` (3, world) = the virtual force of ``LearnedVelocityTunerSystem`` for the ``sensors``
    vector of n bodies (``SensorLayout``). ``params`` = kv sagittal, kv coronal, kd coronal, coronal
    COM offset, max sagittal, max coronal, min contact force, total mass, coronal lean, sagittal curve
    relative to the target (1/0), coronal offset per stride (1/0); ``offsets`` as in ``learned_target_velocity``."""
    F[0] = F[1] = F[2] = 0.0
    stance = round(gait_phase[0])
    o_com = 18 * n
    if sensors[o_com + 6 + stance] < params[6]:
        return
    # The stance-mirrored heading frame (as ``stance_frame``): heading of the pelvis, COM velocity and COM - stance foot.
    yaw = math.atan2(sensors[9 * pelvis + 3], sensors[9 * pelvis])
    c, s = math.cos(yaw), math.sin(yaw)
    o_foot = 9 * n + 3 * feet[stance]
    dx, dy = sensors[o_com] - sensors[o_foot], sensors[o_com + 1] - sensors[o_foot + 1]
    vel0, vel1 = sensors[o_com + 3], sensors[o_com + 4]
    sign = 1.0 if stance == 0 else -1.0
    v0, v1 = c * vel0 + s * vel1, sign * (-s * vel0 + c * vel1)
    d1 = sign * (-s * dx + c * dy)
    vt0, vt1 = learned_target_velocity(x, gait_phase[1], target, stance, k, offsets, params)
    a_sag = params[0] * (vt0 - v0)
    # Mirrored frame: the swing side is -y in either stance.
    d_des = -0.5 * target[2] * params[3]
    a_cor = params[2] * (d_des - d1) + params[1] * (vt1 - v1)
    f0, f1 = a_sag * params[7], a_cor * params[7]
    f0 = -params[4] if f0 < -params[4] else params[4] if f0 > params[4] else f0  # ``clamp``
    f1 = sign * (-params[5] if f1 < -params[5] else params[5] if f1 > params[5] else f1)
    F[0] = c * f0 - s * f1
    F[1] = s * f0 + c * f1


@njit
def tuner_torques(
    sensors: np.ndarray, n: int, F: np.ndarray, gait_phase: np.ndarray, chains: tuple, tau: np.ndarray, out: np.ndarray
) -> None:
    """``velocity_joint_torques`` of the force F into ``tau`` (zeroed) and their generalized forces
    into ``out`` (the joint DOFs), from the ``sensors`` vector of n bodies; ``chains`` as ``velocity_joint_torques``'s."""
    stance = round(gait_phase[0])
    R = sensors[: 9 * n].reshape(n, 3, 3)
    p = sensors[9 * n : 12 * n].reshape(n, 3)
    w = sensors[12 * n : 15 * n].reshape(n, 3)
    o = 18 * n + 6
    velocity_joint_torques(R, p, w, sensors[o : o + 2], sensors[o + 2 : o + 6], F, stance, gait_phase[1], chains, tau)
    _, _, dof_body, dof_axis, dof_joint = chains[7]
    torque_to_generalized_kernel(R, tau, dof_body, dof_axis, dof_joint, out)


def make_learned_velocity_tuner(config: LearnedVelocityTuner, ctx: BuildContext) -> LearnedVelocityTunerSystem:
    where = f"{ctx.source}: blocks.{ctx.slot}"
    if not isinstance(config.key_points, int) or config.key_points < 2:
        raise ConfigError(f"{where}.key_points: {config.key_points!r}; allowed: an integer >= 2 (paper: 11)")
    if config.max_recovery_steps < 0:
        raise ConfigError(f"{where}.max_recovery_steps: {config.max_recovery_steps}; allowed: >= 0")
    if config.recovery_threshold <= 0 or config.coronal_recovery_threshold <= 0:
        raise ConfigError(f"{where}: recovery thresholds must be > 0 m/s")
    if not config.max_coronal_curve > 0:
        raise ConfigError(f"{where}.max_coronal_curve: {config.max_coronal_curve!r}; allowed: > 0 m/s (.inf: unbounded, the paper)")
    if not math.isfinite(config.coronal_lean):
        raise ConfigError(f"{where}.coronal_lean: {config.coronal_lean!r}; allowed: a finite speed [m/s] (0: none, the paper)")
    return LearnedVelocityTunerSystem(ctx.plant, ctx.model, config, skeleton=ctx.skeleton)


REGISTRY.add(LearnedVelocityTuner, make_learned_velocity_tuner)
