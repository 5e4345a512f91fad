"""``!VirtualForce``: speed control by a virtual force at the COM (Coros 2010).

A desired COM acceleration along the character frame's axes,

    a_sagittal = kv_sagittal (V_d,sagittal - v_sagittal)
    a_coronal  = kd_coronal (d_des - d_coronal) + kv_coronal (V_d,coronal - v_coronal)

(d the COM relative to the stance foot, as Cartwheel-3d's IKVMC controller does; d_des =
``coronal_com_offset`` x half the target step width towards the swing side, Cartwheel-3d's
comOffsetCoronal while its walk is not in "panic"),
times the body mass and clamped to +-``max_sagittal`` / +-``max_coronal``, is
realised through J^T on the stance leg (ankle, knee, hip) and the back
(pelvis_torso): each joint gets r x F with r the mass-weighted lever arm of the
bodies the chain moves (stance shank, thigh, pelvis, torso), as in Cartwheel-3d.
Torques act on the joint's child: the stance-leg joints, whose child is on the
foot side, get -r x F. The stance hip also makes up the back's reaction on the pelvis.

The stance ankle's share is filtered (Cartwheel-3d): its pitch part only while the
toes touch the floor and 0.2 < phi < 0.8, bounded to +-``max_ankle_pitch``, and a
toes-down push only while the heel still carries ``min_heel_share`` of the foot's load
(found here: otherwise the sole rolls onto its two toe spheres and spins about the
vertical); its roll part bounded to +-``max_ankle_roll`` and dropped while the foot
rolls faster than 1 rad/s or is rolled onto its heel or front (found here: the roll
torque tipped a heel-only sole onto one sphere, which then spun at 10 rad/s).

Step integral (a departure from Coros 2010, found here): a P law on velocity leaves a
steady speed error (0.03-0.04 m/s at 0.3 and 0.6 m/s on dry ground) and a coronal bias
that adds up to a metre of lateral drift a minute. At each step end the mean COM velocity
of the finished step, in the character frame, moves a speed offset added to the targets,

    offset += k_step (mean V_d - V_step)       (per axis, bounded by +-max_offset_*)

with the target averaged over the same ticks as the velocity (found here: against the target at
the step end, a 0.25 m/s^2 ramp read as a 0.07 m/s lag every step, wound the offset from -0.04
to +0.045 m/s over the ramp from 0.3 to 0.9 m/s and made the speed overshoot to 0.97 m/s;
docs/CONTROL.md#step-integral-against-the-mean-target-of-the-step)

like the paper's K_off of section 5.4. ``step_integral_* = 0`` is the original law.

Outputs ``velocity_torque`` (generalized forces, size nv), ``virtual_force`` (world [N])
and ``speed_offset`` ([sagittal, coronal] m/s).
"""

import dataclasses

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import Skeleton, clamp, cross, heading_of, yaw_matrix
from hydrowalk.ports import ConnectedInputs
from hydrowalk.registry import REGISTRY


@dataclasses.dataclass
class VirtualForce:
    """Virtual COM force towards the target speeds, through the stance leg and back."""

    kv_sagittal: float = 30.0
    """Sagittal speed gain [1/s]. Default 30."""
    kv_coronal: float = 9.0
    """Coronal speed gain [1/s]. Default 9."""
    kd_coronal: float = 20.0
    """Coronal position gain on the COM offset from the stance foot [1/s^2]. Default 20."""
    coronal_com_offset: float = 1.0
    """Where the coronal position term wants the COM: this share of half the target step width
    from the stance foot towards the swing side [-]; 1 is Cartwheel-3d's comOffsetCoronal, 0 pulls
    the COM over the stance foot (docs/PARAMETERS.md). Default 1."""
    max_sagittal: float = 60.0
    """Bound of the sagittal force [N]. Default 60."""
    max_coronal: float = 100.0
    """Bound of the coronal force [N]. Default 100."""
    back_share: float = 0.5
    """Fraction of the back's J^T torque applied at pelvis_torso [-]. Default 0.5."""
    max_ankle_roll: float = 20.0
    """Bound of the stance ankle's roll torque [N m]. Default 20."""
    max_ankle_pitch: float = 30.0
    """Bound of the stance ankle's pitch torque [N m]. Default 30."""
    min_heel_share: float = 0.2
    """A toes-down ankle push is dropped while the heel carries less than this share of
    the stance foot's force: the sole would roll onto its toes and spin [-]. Default 0.2."""
    toe_force: float = 10.0
    """Toe contact force above which the ankle may push in pitch [N]. Default 10."""
    min_contact_force: float = 20.0
    """No virtual force while the stance foot carries less than this [N]. Default 20."""
    step_integral_sagittal: float = 0.3
    """Step-end gain of the sagittal speed offset [-] (0 = Coros 2010's P law). Default 0.3."""
    step_integral_coronal: float = 0.3
    """Step-end gain of the coronal speed offset [-] (0 = Coros 2010's P law). Default 0.3."""
    max_offset_sagittal: float = 0.06
    """Bound of the sagittal speed offset [m/s]: it trims a bias; a larger one lets the slow
    (0.3 m/s) walk stall and fall. Default 0.06."""
    max_offset_coronal: float = 0.2
    """Bound of the coronal speed offset [m/s]. Default 0.2."""
    period: float = 1e-3
    """Update period of the step averages (match GaitPhase) [s]. Default 1e-3."""


class VirtualForceSystem(ConnectedInputs, LeafSystem):
    """Virtual force speed control.

    .. pydrake_system::

        name: VirtualForce
        input_ports:
        - sensors
        - gait_phase
        - target
        - start_weight (optional)
        output_ports:
        - velocity_torque
        - virtual_force
        - speed_offset
    """

    optional_inputs = frozenset({"start_weight"})

    def __init__(self, plant, model, config: VirtualForce, skeleton: Skeleton | None = None) -> None:
        super().__init__()
        sk = self.skeleton = skeleton or Skeleton(plant, model)
        self._cfg = config
        self._legs = []
        for side in ("l", "r"):
            ankle, knee, hip = sk.j(f"{side}_ankle"), sk.j(f"{side}_knee"), sk.j(f"{side}_hip")
            shank, thigh = sk.child[knee], sk.child[hip]
            self._legs.append((ankle, knee, hip, shank, thigh, sk.child[ankle]))
        self._back = sk.j("pelvis_torso")
        self._torso = sk.child[self._back]
        self._pelvis = sk.root_body
        self._sl = SensorLayout(sk.n_bodies)
        self._sensors = self.DeclareVectorInputPort("sensors", self._sl.size)
        self._phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
        self._target = self.DeclareVectorInputPort("target", 3)
        self._start_weight = self.DeclareVectorInputPort("start_weight", 1)
        # State: speed offsets (sagittal, coronal), the running step's velocity sums, target sums and
        # tick count, and 1 if the start block held the walk during the running step.
        self.DeclareDiscreteState(np.zeros(8))
        self.DeclarePeriodicDiscreteUpdateEvent(config.period, 0.0, self._update)
        self._gains = np.array([config.step_integral_sagittal, config.step_integral_coronal])
        self._bounds = np.array([config.max_offset_sagittal, config.max_offset_coronal])
        tickets = {self._sensors.ticket(), self._phase.ticket(), self._target.ticket(), self.xd_ticket()}
        self.DeclareVectorOutputPort("velocity_torque", sk.nv, self._calc, prerequisites_of_calc=tickets)
        self.DeclareVectorOutputPort("virtual_force", 3, self._calc_force, prerequisites_of_calc=tickets)
        self.DeclareVectorOutputPort("speed_offset", 2, self._calc_offset, prerequisites_of_calc={self.xd_ticket()})

    def step_update(self, x: np.ndarray, sv, target: np.ndarray, step_event: bool, starting: bool = False) -> np.ndarray:
        """Next state [offset (2), velocity sums (2), target sums (2), ticks, start flag] after one
        controller tick. A step during which the start block held the walk (``starting``: its
        ``start_weight`` > 0) is not learned from: in the weight shift from standing the COM moves
        while the target is still 0 (found here: learning from it set the offset to -0.06 m/s and
        ``coros2010_start`` fell at 4.6 s in 3 of 3 runs)."""
        v = yaw_matrix(heading_of(sv.R[self.skeleton.root_body])).T @ sv.com_velocity
        x = x.copy()
        if step_event and x[6] > 0:
            if x[7] == 0:
                error = (x[4:6] - x[2:4]) / x[6]
                x[0:2] = np.clip(x[0:2] + self._gains * error, -self._bounds, self._bounds)
            x[2:8] = 0.0
        x[2:4] += v[:2]
        x[4:6] += target[:2]
        x[6] += 1.0
        if starting:
            x[7] = 1.0
        return x

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        if not np.any(self._gains):
            return
        x = context.get_discrete_state(0).get_value()
        sv = self._sl.unpack(self._sensors.Eval(context))
        event = self._phase.Eval(context)[3] > 0.5
        starting = self.has_input(self._start_weight, context) and self._start_weight.Eval(context)[0] > 0.0
        discrete_state.set_value(0, self.step_update(x, sv, self._target.Eval(context), event, starting))

    def _targets(self, context: Context) -> np.ndarray:
        target = np.array(self._target.Eval(context), float)
        target[:2] += context.get_discrete_state(0).get_value()[0:2]
        return target

    def _calc_offset(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state(0).get_value()[0:2])

    def force(self, sv, stance: int, target: np.ndarray) -> np.ndarray:
        """The virtual force at the COM, world frame [N]."""
        cfg, sk = self._cfg, self.skeleton
        if sv.foot_force[stance] < cfg.min_contact_force:
            return np.zeros(3)
        Rh = yaw_matrix(heading_of(sv.R[sk.root_body]))
        foot = self._legs[stance][5]
        d = Rh.T @ (sv.com - sv.p[foot])
        v = Rh.T @ sv.com_velocity
        a_sag = cfg.kv_sagittal * (target[0] - v[0])
        toward_swing = -1.0 if stance == 0 else 1.0
        d_des = toward_swing * 0.5 * target[2] * cfg.coronal_com_offset
        a_cor = cfg.kd_coronal * (d_des - d[1]) + cfg.kv_coronal * (target[1] - v[1])
        f = np.array(
            [clamp(a_sag * sk.total_mass, -cfg.max_sagittal, cfg.max_sagittal), clamp(a_cor * sk.total_mass, -cfg.max_coronal, cfg.max_coronal), 0.0]
        )
        return Rh @ f

    def joint_torques(self, sv, gait_phase: np.ndarray, target: np.ndarray) -> np.ndarray:
        cfg, sk = self._cfg, self.skeleton
        stance = round(gait_phase[0])
        phi = gait_phase[1]
        tau = np.zeros((sk.n_joints, 3))
        F = self.force(sv, stance, target)
        if not np.any(F):
            return tau
        ankle, knee, hip, shank, thigh, foot = self._legs[stance]
        m = sk.masses
        chain = np.array([shank, thigh, self._pelvis, self._torso])
        mass = m[chain].sum()
        pj = sk.joint_positions_world(sv.R, sv.p)
        mp = m[chain][:, None] * sv.p[chain]
        f1 = (mp.sum(axis=0) - mass * pj[ankle]) / mass
        f2 = (mp[1:].sum(axis=0) - m[chain][1:].sum() * pj[knee]) / mass
        f3 = (mp[2:].sum(axis=0) - m[chain][2:].sum() * pj[hip]) / mass
        f4 = (mp[3] - m[self._torso] * pj[self._back]) / mass
        t_ankle = -cross(f1, F)
        # Ankle filter in the foot frame (x roll, y pitch).
        R_f = sv.R[foot]
        local = R_f.T @ t_ankle
        w_local = R_f.T @ sv.w[foot]
        toe = sv.heel_toe_force[2 * stance + 1] > cfg.toe_force
        if not toe or phi < 0.2 or phi > 0.8 or abs(w_local[1]) > 1.0:
            local[1] = 0.0
        if (w_local[0] < -0.2 and local[0] > 0) or (w_local[0] > 0.2 and local[0] < 0) or abs(w_local[0]) > 1.0:
            local[0] = 0.0
        heel, front = sv.heel_toe_force[2 * stance], sv.heel_toe_force[2 * stance + 1]
        load = max(float(sv.foot_force[stance]), 1e-9)
        if local[1] > 0 and heel < cfg.min_heel_share * load:
            local[1] = 0.0
        if min(heel, front) < cfg.min_heel_share * load:
            # A sole rolled onto its heel or its front stands on two spheres: a roll torque
            # would tip it onto one and let it spin about the vertical.
            local[0] = 0.0
        local[0] = clamp(local[0], -cfg.max_ankle_roll, cfg.max_ankle_roll)
        local[1] = clamp(local[1], -cfg.max_ankle_pitch, cfg.max_ankle_pitch)
        tau[ankle] = R_f @ local
        tau[knee] = -cross(f2, F)
        tau[hip] = -cross(f3, F)
        tau[self._back] = cfg.back_share * cross(f4, F)
        # The back's torque pushes back on the pelvis: the stance hip makes it up.
        tau[hip] -= tau[self._back]
        return tau

    def _calc(self, context: Context, output: BasicVector) -> None:
        sensors = self._sensors.Eval(context)
        sv = self._sl.unpack(sensors)
        tau = self.joint_torques(sv, self._phase.Eval(context), self._targets(context))
        out = np.zeros(self.skeleton.nv)
        out[6:] = self.skeleton.torque_to_generalized(sv.R, tau)
        output.SetFromVector(out)

    def _calc_force(self, context: Context, output: BasicVector) -> None:
        sv = self._sl.unpack(self._sensors.Eval(context))
        output.SetFromVector(self.force(sv, round(self._phase.Eval(context)[0]), self._targets(context)))


def make_virtual_force(config: VirtualForce, ctx: BuildContext) -> VirtualForceSystem:
    return VirtualForceSystem(ctx.plant, ctx.model, config, skeleton=ctx.skeleton)


REGISTRY.add(VirtualForce, make_virtual_force)
