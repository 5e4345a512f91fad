"""``!ImmersedIpm``: foot placement of the paper (5.2): the IPM only while falling, plus an adaptive offset.

5.2.1 - the swing foot follows the user's trajectory while the COM rises and the
inverted pendulum takes over once the COM's vertical velocity turns downward (the
paper's falling phase, V_COM > 0 with its y axis down; here v_z < -``falling_speed``,
latched for the rest of the step; the target moves from the user's placement to the
IPM's over ``handover`` of phase) and for the whole step during a recovery step (the
optional ``recovery`` input, from ``!LearnedVelocityTuner``).

5.2.2 - the placement is P = P_IPM - alpha V_d + Delta_s along each character-frame
axis, and at every step end Delta_s <- clip(Delta_s + beta (V - V_d), +-max_offset),
V the step's mean COM velocity (heading frame), V_d the target (paper: max 0.09 m). With
``offset_hold_steps`` N, a step during which the target changed and the N - 1 steps after it
leave Delta_s as it is, so the walk's transient towards a new target is not integrated as a
steady error (docs/CONTROL.md#foot-placement-offset-after-a-speed-change).

Swing-foot trajectory (as ``!LinearIpm``): horizontally a fraction s(phi) of the way
from the lift-off position to the placement target, vertically the ``height`` knots
above the ankle's flat-foot height. Before the falling phase the target is the user's:
the same formula with the COM velocity measured at lift-off (``rising_velocity: lift_off``:
the step is planned once, and not corrected while the body rises) or the target velocity
(``target``) in place of the current one, so a reference whose
s(phi) stays 0 early lifts the foot straight up (paper figure 1) and the IPM moves it
only once the body falls. s and the height come from the optional
``swing_foot_reference`` input ([h(phi), s(phi), h(phi + dt/T), s(phi + dt/T)], from
``!ReferenceCombiner``) or else from the reference controller.

Outputs ``swing_foot_target`` = [ankle target position (world, 3), its velocity (3)] and
``foot_placement_state`` = [falling (0/1), Delta_s sagittal, Delta_s coronal].
State (discrete, updated every ``period``): lift-off position, valid flag, Delta_s,
falling latch, running sum and count of the step's COM velocity, the planned velocity, the last
tick's target, whether it changed during the step, and the step ends still held.
"""

import dataclasses
import math

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues

from hydrowalk._jit import njit
from hydrowalk.buffers import writable
from hydrowalk.build_context import BuildContext
from hydrowalk.control.linear_ipm import SWING_FOOT_TARGET_SIZE, IpmPlacement, IpmPlacementSystem
from hydrowalk.control.reference import CompiledReference, ReferenceStack, scenario_reference
from hydrowalk.control.skeleton import GRAVITY, Skeleton, clamp
from hydrowalk.errors import ConfigError
from hydrowalk.registry import REGISTRY

SWING_FOOT_REFERENCE_SIZE = 4
FOOT_PLACEMENT_STATE_SIZE = 3

# Discrete state layout.
_LIFT = slice(0, 3)
_VALID = 3
_DELTA = slice(4, 6)
_FALLING = 6
_VSUM = slice(7, 9)
_VSUM_X, _VSUM_Y = _VSUM.start, _VSUM.start + 1  # for the kernels
_COUNT = 9
_PLANNED = slice(10, 12)
_ONSET = 12
_PREV_TARGET = slice(13, 15)
_CHANGED = 15
_HOLD = 16
_STATE_SIZE = 17
RISING_VELOCITIES = ("lift_off", "target")


@dataclasses.dataclass
class ImmersedIpm(IpmPlacement):
    """Inverted-pendulum foot placement only while falling, with the adaptive per-step offset (paper 5.2)."""

    beta: float = 0.1
    """Offset learning rate: Delta_s += beta (V - V_d) per step [s]. Default 0.1."""
    max_offset: float = 0.09
    """Bound of each component of Delta_s [m] (paper: 0.09). Default 0.09."""
    rising_velocity: str = "lift_off"
    """Velocity of the user's trajectory before the falling phase: lift_off (the COM velocity measured at
    lift-off: the step is planned once and not corrected until the body falls) or target (V_d). Default lift_off."""
    falling_speed: float = 0.0
    """The COM falls when its vertical velocity is below -falling_speed [m/s]. Default 0."""
    handover: float = 0.1
    """Phase over which the target moves from the user's placement to the IPM's once the body falls
    (a linear blend; 0 = a jump) [-]. Default 0.1."""
    min_falling_phase: float = 0.0
    """The falling phase cannot start before this phase (the previous step's fall may last past the strike) [-]. Default 0."""
    offset_hold_steps: int = 0
    """Step ends at which Delta_s is not updated after a target change, counting the step the target
    changed in: the walk's transient while it follows a new speed is not learned as a steady error;
    0 = none, the paper (docs/PARAMETERS.md) [-]. Default 0."""


class ImmersedIpmSystem(IpmPlacementSystem):
    """Swing-foot target: user trajectory while rising, IPM while falling or recovering.

    .. pydrake_system::

        name: ImmersedIpm
        input_ports:
        - sensors
        - gait_phase
        - target
        - recovery (optional)
        - swing_foot_reference (optional)
        output_ports:
        - swing_foot_target
        - foot_placement_state
    """

    optional_inputs = frozenset({"recovery", "swing_foot_reference"})

    def __init__(self, plant, model, config: ImmersedIpm, reference: CompiledReference, skeleton: Skeleton | None = None) -> None:
        super().__init__(plant, model, config, reference, skeleton)
        self._profile = ReferenceStack([reference])
        self._one = np.ones(1)
        self._vz = self._sl.com_velocity.start + 2
        # ``placement_xy``'s params.
        self._params = np.array([config.sagittal_gain, config.coronal_gain, config.alpha, config.alpha_coronal, *config.sagittal_limits, *config.coronal_limits], dtype=float)
        self._recovery = self.DeclareVectorInputPort("recovery", 1)
        self._swing_ref = self.DeclareVectorInputPort("swing_foot_reference", SWING_FOOT_REFERENCE_SIZE)
        self.DeclareDiscreteState(np.zeros(_STATE_SIZE))
        self.DeclarePeriodicDiscreteUpdateEvent(config.period, 0.0, self._update)
        tickets = {
            self._sensors.ticket(),
            self._phase.ticket(),
            self._target.ticket(),
            self._recovery.ticket(),
            self._swing_ref.ticket(),
            self.xd_ticket(),
        }
        self.DeclareVectorOutputPort("swing_foot_target", SWING_FOOT_TARGET_SIZE, self._calc, prerequisites_of_calc=tickets)
        self.DeclareVectorOutputPort("foot_placement_state", FOOT_PLACEMENT_STATE_SIZE, self._calc_state, prerequisites_of_calc=tickets)

    # --- pieces (public for tests) -------------------------------------------------------
    @staticmethod
    def heading_velocity(sv, root_body: int) -> np.ndarray:
        R = sv.R[root_body]
        c, s = _heading_cos_sin(R[1, 0], R[0, 0])
        v = sv.com_velocity
        return np.array([c * v[0] + s * v[1], -s * v[0] + c * v[1]])

    def next_state(self, x: np.ndarray, sensors: np.ndarray, gait_phase: np.ndarray, target: np.ndarray) -> np.ndarray:
        """The state after one update: on a step event, lift-off and Delta_s <- Delta_s + beta (V - V_d)."""
        cfg = self._cfg
        x = x.copy()
        if x[_VALID] > 0.5 and (target[0] != x[_PREV_TARGET.start] or target[1] != x[_PREV_TARGET.start + 1]):
            x[_CHANGED] = 1.0
        x[_PREV_TARGET] = target[:2]
        if gait_phase[3] > 0.5 or x[_VALID] < 0.5:
            sv = self._sl.unpack(sensors)
            v = self.heading_velocity(sv, self.skeleton.root_body)
            if x[_CHANGED] > 0.5:
                x[_HOLD] = float(cfg.offset_hold_steps)
                x[_CHANGED] = 0.0
            held = x[_HOLD] > 0.5
            x[_HOLD] = max(x[_HOLD] - 1.0, 0.0)
            if x[_VALID] > 0.5 and x[_COUNT] > 0 and not held:
                mean_v = x[_VSUM] / x[_COUNT]
                delta = x[_DELTA] + cfg.beta * (mean_v - target[:2])
                x[_DELTA] = np.minimum(np.maximum(delta, -cfg.max_offset), cfg.max_offset)
            x[_LIFT] = self.ankle_position(sv, 1 - round(float(gait_phase[0])))
            x[_PLANNED] = v if cfg.rising_velocity == "lift_off" else target[:2]
            x[_VALID] = 1.0
            x[_FALLING] = 0.0
            x[_VSUM] = 0.0
            x[_COUNT] = 0.0
        else:
            ipm_tick(x, sensors, self._sl.n, self.skeleton.root_body, gait_phase[1], cfg.falling_speed, cfg.min_falling_phase)
        return x

    def placement(
        self,
        sv,
        stance: int,
        target: np.ndarray,
        com: np.ndarray,
        velocity: np.ndarray,
        delta: np.ndarray,
        use_ipm: bool,
        planned: np.ndarray | None = None,
    ) -> np.ndarray:
        """World position of the placement target on the floor: IPM of the measured velocity
        (``use_ipm``) or of the user's planned velocity (``planned``, heading frame; V_d when None), - alpha V_d + Delta_s."""
        R = sv.R[self.skeleton.root_body]
        c, s = _heading_cos_sin(R[1, 0], R[0, 0])
        foot_z = float(sv.p[self._feet[stance]][2])
        v = target[:2] if planned is None else planned
        x, y = placement_xy(
            c, s, foot_z, stance, target, com[0], com[1], com[2], velocity[0], velocity[1], delta[0], delta[1], use_ipm, v[0], v[1], self._params
        )  # fmt: skip
        return np.array([x, y, 0.0])

    def swing_profile(self, phi: float) -> np.ndarray:
        return self._profile.blend_swing(self._one, phi, min(phi + 1e-3 / self._T, 1.0))

    def evaluate(
        self,
        sensors: np.ndarray,
        gait_phase: np.ndarray,
        target: np.ndarray,
        x: np.ndarray,
        recovery: bool,
        profile: np.ndarray | None,
        out: np.ndarray | None = None,
    ) -> tuple[np.ndarray, bool]:
        """(swing_foot_target, whether the IPM drives it) for state ``x``; the target written into ``out`` when given."""
        cfg = self._cfg
        stance = round(float(gait_phase[0]))
        phase = float(gait_phase[1])
        if x[_VALID] < 0.5 or gait_phase[3] > 0.5:
            sv = self._sl.unpack(sensors)
            lift_off = self.ankle_position(sv, 1 - stance)
            planned = self.heading_velocity(sv, self.skeleton.root_body) if cfg.rising_velocity == "lift_off" else target[:2]
        else:
            lift_off, planned = x[_LIFT], x[_PLANNED]
        falling = x[_FALLING] > 0.5
        use_ipm = bool(recovery or falling or (sensors[self._vz] < -cfg.falling_speed and phase >= cfg.min_falling_phase))
        onset = x[_ONSET] if falling else phase
        blend = 1.0 if recovery or cfg.handover <= 0 else clamp((phase - onset) / cfg.handover, 0.0, 1.0)
        if profile is None:
            profile = self.swing_profile(clamp(phase, 0.0, 1.0))
        out = writable(out, SWING_FOOT_TARGET_SIZE)
        ipm_swing_target(
            sensors, self._sl.n, self.skeleton.root_body, self._feet[stance], stance, target, lift_off, planned, x[_DELTA], use_ipm,
            blend, profile, self._params, self._rest_height, out,
        )  # fmt: skip
        return out, use_ipm

    # --- Drake callbacks ---------------------------------------------------------------
    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        x = context.get_discrete_state(0).get_value()
        discrete_state.set_value(0, self.next_state(x, self._sensors.Eval(context), self._phase.Eval(context), self._target.Eval(context)))

    def warm_up(self, context: Context) -> None:
        """Load the kernels of a tick within a step on scratch copies of the state, so that their first
        use (a step's second tick) does not fall inside a run's timed loop: ``ipm_tick`` and
        ``ipm_swing_target`` of the lift-off and planned velocity read from the state, whose arrays
        are read-only (a kernel of its own for numba)."""
        cfg, gait_phase, sensors = self._cfg, self._phase.Eval(context), self._sensors.Eval(context)
        x = context.get_discrete_state(0).get_value().copy()
        ipm_tick(x, sensors, self._sl.n, self.skeleton.root_body, gait_phase[1], cfg.falling_speed, cfg.min_falling_phase)
        x[_VALID] = 1.0
        x.setflags(write=False)
        within_step = gait_phase.copy()
        within_step[3] = 0.0
        recovery, profile = self._inputs(context)
        self.evaluate(sensors, within_step, self._target.Eval(context), x, recovery, profile)

    def _inputs(self, context: Context):
        recovery = bool(self.has_input(self._recovery, context) and self._recovery.Eval(context)[0] > 0.5)
        profile = self._swing_ref.Eval(context) if self.has_input(self._swing_ref, context) else None
        return recovery, profile

    def _calc(self, context: Context, output: BasicVector) -> None:
        recovery, profile = self._inputs(context)
        x = context.get_discrete_state(0).get_value()
        self.evaluate(
            self._sensors.Eval(context), self._phase.Eval(context), self._target.Eval(context), x, recovery, profile, output.get_mutable_value()
        )

    def _calc_state(self, context: Context, output: BasicVector) -> None:
        recovery, _ = self._inputs(context)
        x = context.get_discrete_state(0).get_value()
        falling = recovery or x[_FALLING] > 0.5
        if not falling:
            vz = self._sensors.Eval(context)[self._sl.com_velocity.start + 2]
            falling = bool(vz < -self._cfg.falling_speed and self._phase.Eval(context)[1] >= self._cfg.min_falling_phase)
        output.SetFromVector([1.0 if falling else 0.0, x[4], x[5]])


@njit
def _heading_cos_sin(R10: float, R00: float) -> tuple[float, float]:
    """cos and sin of the heading (yaw) of a rotation with entries R[1, 0], R[0, 0]."""
    yaw = math.atan2(R10, R00)
    return math.cos(yaw), math.sin(yaw)


@njit
def ipm_tick(x: np.ndarray, sensors: np.ndarray, n: int, root: int, phase: float, falling_speed: float, min_falling_phase: float) -> None:
    """``ImmersedIpmSystem.next_state`` within a step, on ``x`` in place: the falling latch (and its
    onset phase) once the COM's vertical velocity is below -falling_speed from ``min_falling_phase``,
    and the COM velocity in the heading frame of the root added to the step's sum (``sensors`` of n bodies)."""
    o = 18 * n
    if sensors[o + 5] < -falling_speed and phase >= min_falling_phase and x[_FALLING] < 0.5:
        x[_FALLING] = 1.0
        x[_ONSET] = phase
    c, s = _heading_cos_sin(sensors[9 * root + 3], sensors[9 * root])
    v0, v1 = sensors[o + 3], sensors[o + 4]
    x[_VSUM_X] += c * v0 + s * v1
    x[_VSUM_Y] += -s * v0 + c * v1
    x[_COUNT] += 1.0


@njit
def _ipm_offset(v: float, h: float) -> float:
    """``linear_ipm.ipm_step`` for one component: v sqrt(h/g + v^2/(4 g^2))."""
    return v * math.sqrt(h / GRAVITY + v * v / (4.0 * GRAVITY * GRAVITY))


@njit
def _clamp(x: float, lo: float, hi: float) -> float:
    return lo if x < lo else hi if x > hi else x


@njit
def placement_xy(
    c: float,
    s: float,
    foot_z: float,
    stance: int,
    target: np.ndarray,
    com0: float,
    com1: float,
    com2: float,
    vel0: float,
    vel1: float,
    delta0: float,
    delta1: float,
    use_ipm: bool,
    planned0: float,
    planned1: float,
    params: np.ndarray,
) -> tuple[float, float]:
    """x and y (world) of the placement target of ``ImmersedIpmSystem.placement`` for the heading's
    cos and sin (c, s), the COM at ``com``, the IPM of the COM velocity (``use_ipm``) or of the
    planned velocity (heading frame); ``params`` = sagittal gain, coronal gain, alpha, alpha coronal,
    sagittal limits (2), coronal limits (2)."""
    h = com2 - foot_z
    h = 0.1 if 0.1 > h else h  # max(h, 0.1), as Python's
    if use_ipm:
        # Rh^T v with Rh = Rz(heading).
        v0, v1 = c * vel0 + s * vel1, -s * vel0 + c * vel1
    else:
        v0, v1 = planned0, planned1
    sag = params[0] * _ipm_offset(v0, h) - params[2] * target[0] + delta0
    cor = params[1] * _ipm_offset(v1, h) - params[3] * target[1] + delta1
    outward = -1.0 if stance == 0 else 1.0
    cor = cor + outward * 0.5 * target[2]
    sag = _clamp(sag, params[4], params[5])
    cor = outward * _clamp(outward * cor, params[6], params[7])
    return com0 + (c * sag - s * cor), com1 + (s * sag + c * cor)


@njit
def ipm_swing_target(
    sensors: np.ndarray,
    n: int,
    root: int,
    foot: int,
    stance: int,
    target: np.ndarray,
    lift_off: np.ndarray,
    planned: np.ndarray,
    delta: np.ndarray,
    use_ipm: bool,
    blend: float,
    profile: np.ndarray,
    params: np.ndarray,
    rest_height: float,
    out: np.ndarray,
) -> None:
    """``out`` = ``swing_foot_target`` of ``ImmersedIpmSystem`` (ankle target, its velocity) from the
    ``sensors`` vector of n bodies: the user's placement (``planned`` velocity), blended by ``blend``
    towards the IPM's when ``use_ipm``, a fraction s of the way from ``lift_off``, at the height h
    above ``rest_height`` (``profile`` = h, s now and one tick later), at the COM now and one tick later."""
    c, s = _heading_cos_sin(sensors[9 * root + 3], sensors[9 * root])
    foot_z = sensors[9 * n + 3 * foot + 2]
    o = 18 * n
    com0, com1, com2 = sensors[o], sensors[o + 1], sensors[o + 2]
    vel0, vel1, vel2 = sensors[o + 3], sensors[o + 4], sensors[o + 5]
    dt = 1e-3
    for k in range(2):
        a0, a1, a2 = (com0, com1, com2) if k == 0 else (com0 + vel0 * dt, com1 + vel1 * dt, com2 + vel2 * dt)
        px, py = placement_xy(c, s, foot_z, stance, target, a0, a1, a2, vel0, vel1, delta[0], delta[1], False, planned[0], planned[1], params)
        if use_ipm:
            ix, iy = placement_xy(c, s, foot_z, stance, target, a0, a1, a2, vel0, vel1, delta[0], delta[1], True, 0.0, 0.0, params)
            px, py = px + blend * (ix - px), py + blend * (iy - py)
        h, f = profile[2 * k], profile[2 * k + 1]
        out[3 * k] = (1.0 - f) * lift_off[0] + f * px
        out[3 * k + 1] = (1.0 - f) * lift_off[1] + f * py
        out[3 * k + 2] = rest_height + h
    for a in range(3):
        out[3 + a] = (out[3 + a] - out[a]) / dt


def make_immersed_ipm(config: ImmersedIpm, ctx: BuildContext) -> ImmersedIpmSystem:
    where = f"{ctx.source}: blocks.{ctx.slot}"
    if config.rising_velocity not in RISING_VELOCITIES:
        raise ConfigError(f"{where}.rising_velocity: {config.rising_velocity!r}; allowed: {', '.join(RISING_VELOCITIES)}")
    if config.beta < 0:
        raise ConfigError(f"{where}.beta: {config.beta}; allowed: >= 0")
    if config.max_offset < 0:
        raise ConfigError(f"{where}.max_offset: {config.max_offset}; allowed: >= 0")
    if not isinstance(config.offset_hold_steps, int) or config.offset_hold_steps < 0:
        raise ConfigError(f"{where}.offset_hold_steps: {config.offset_hold_steps!r}; allowed: an integer >= 0 (0: none, the paper)")
    for key in ("sagittal_limits", "coronal_limits"):
        lim = getattr(config, key)
        if len(lim) != 2 or lim[0] > lim[1]:
            raise ConfigError(f"{where}.{key}: {lim!r}; allowed: [min, max] with min <= max")
    ref = CompiledReference(scenario_reference(ctx, override=config.reference))
    return ImmersedIpmSystem(ctx.plant, ctx.model, config, ref, skeleton=ctx.skeleton)


REGISTRY.add(ImmersedIpm, make_immersed_ipm)
