"""``!LinearIpm``: inverted-pendulum foot placement of Coros 2010, over the whole step.

The inverted pendulum model (constant leg length, the COM coming to rest at the apex
of the next step) puts the next foot strike at

    d = v sqrt(h / g + v^2 / (4 g^2))

ahead of the COM along each character-frame axis (v the COM velocity, h the COM
height above the stance foot). Coros et al. 2010 shift it by -alpha V_d for a
desired velocity V_d: P = COM + R_heading (d - alpha V_d) + lateral step offset.

The swing foot (its ankle) follows the user-specified trajectory of the reference
controller (``swing_foot``): horizontally a fraction s(phi) of the way from where it
lifted off to the placement target P (recomputed every tick, so it reacts to the
actual COM motion all step long), vertically the ``height`` knots above its
flat-foot height. Output ``swing_foot_target`` = [ankle target position (world,
3), its velocity (world, 3)].
"""

import dataclasses

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.reference import CompiledReference, scenario_reference
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import GRAVITY, Skeleton, clamp, heading_of, yaw_matrix
from hydrowalk.ports import ConnectedInputs
from hydrowalk.registry import REGISTRY

SWING_FOOT_TARGET_SIZE = 6


def ipm_step(v: np.ndarray, h: float, g: float = GRAVITY) -> np.ndarray:
    """Inverted-pendulum step offset d = v sqrt(h/g + v^2/(4 g^2)) per component."""
    v = np.asarray(v, float)
    return v * np.sqrt(h / g + v * v / (4.0 * g * g))


def rest_ankle_height(model) -> float:
    """Ankle height above the floor when the foot rests flat (its sole spheres touch z = 0) [m]."""
    foot = model.spec.body("l_foot")
    lowest = min(s.center[2] - s.radius for s in foot.contact) if foot.contact else -0.033
    return float(np.asarray(model.spec.joint("l_ankle").position_in_child)[2] - lowest)


@dataclasses.dataclass
class IpmPlacement:
    """Settings every inverted-pendulum foot-placement block shares (``!LinearIpm``, ``!ImmersedIpm``)."""

    reference: str = ""
    """Reference controller holding the swing-foot trajectory; empty = the scenario's first. Default empty."""
    alpha: float = 0.05
    """Sagittal correction: the target moves back by alpha x target speed [s]. Default 0.05."""
    alpha_coronal: float = 0.05
    """Coronal correction per coronal target speed [s]. Default 0.05."""
    sagittal_gain: float = 1.0
    """Multiplies the IPM's sagittal offset (Cartwheel-3d's IKVMC uses 1.1) [-]. Default 1."""
    coronal_gain: float = 1.0
    """Multiplies the IPM's coronal offset (Cartwheel-3d's IKVMC uses 1.3) [-]. Default 1."""
    sagittal_limits: list[float] = dataclasses.field(default_factory=lambda: [-0.3, 0.6])
    """Bounds of the sagittal offset from the COM [m]. Default [-0.3, 0.6]."""
    coronal_limits: list[float] = dataclasses.field(default_factory=lambda: [-0.1, 0.35])
    """Bounds of the outward coronal offset from the COM (positive = away from the stance foot) [m]. Default [-0.1, 0.35]."""
    period: float = 1e-3
    """Update period of the once-per-step state [s] (match GaitPhase). Default 1e-3."""


@dataclasses.dataclass
class LinearIpm(IpmPlacement):
    """Inverted-pendulum foot placement corrected by -alpha V_d (Coros 2010)."""


class IpmPlacementSystem(ConnectedInputs, LeafSystem):
    """What the inverted-pendulum foot placements share: the skeleton, the feet and ankles, the
    rest ankle height, and the ``sensors``, ``gait_phase`` and ``target`` inputs (declared first)."""

    def __init__(self, plant, model, config: IpmPlacement, reference: CompiledReference, skeleton: Skeleton | None) -> None:
        super().__init__()
        sk = self.skeleton = skeleton or Skeleton(plant, model)
        self._cfg = config
        self._ref = reference
        self._T = reference.step_time
        self._feet = (sk.b("l_foot"), sk.b("r_foot"))
        self._ankles = (sk.j("l_ankle"), sk.j("r_ankle"))
        self._rest_height = rest_ankle_height(model)
        self._sl = SensorLayout(sk.n_bodies)
        self._sensors = self.DeclareVectorInputPort("sensors", self._sl.size)
        self._phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
        self._target = self.DeclareVectorInputPort("target", 3)

    def ankle_position(self, sv, side: int) -> np.ndarray:
        j = self._ankles[side]
        sk = self.skeleton
        return sv.p[sk.child[j]] + sv.R[sk.child[j]] @ sk.pos_in_child[j]


class LinearIpmSystem(IpmPlacementSystem):
    """Swing-foot target from the IPM and the reference swing-foot trajectory.

    .. pydrake_system::

        name: LinearIpm
        input_ports:
        - sensors
        - gait_phase
        - target
        - swing_foot_reference (optional)
        output_ports:
        - swing_foot_target
    """

    optional_inputs = frozenset({"swing_foot_reference"})
    """``swing_foot_reference`` (from ``!ReferenceCombiner``): [h(phi), s(phi), h(phi + dt/T), s(phi + dt/T)]
    replacing the reference's own swing-foot lift and horizontal fraction."""

    def __init__(self, plant, model, config: LinearIpm, reference: CompiledReference, skeleton: Skeleton | None = None) -> None:
        super().__init__(plant, model, config, reference, skeleton)
        self._swing_ref = self.DeclareVectorInputPort("swing_foot_reference", 4)
        # State: swing ankle lift-off position (3), valid flag.
        self.DeclareDiscreteState(np.zeros(4))
        self.DeclarePeriodicDiscreteUpdateEvent(config.period, 0.0, self._update)
        self.DeclareVectorOutputPort(
            "swing_foot_target",
            SWING_FOOT_TARGET_SIZE,
            self._calc,
            prerequisites_of_calc={
                self._sensors.ticket(),
                self._phase.ticket(),
                self._target.ticket(),
                self._swing_ref.ticket(),
                self.xd_ticket(),
            },
        )

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        gp = self._phase.Eval(context)
        x = context.get_discrete_state(0).get_value()
        if gp[3] > 0.5 or x[3] < 0.5:
            sv = self._sl.unpack(self._sensors.Eval(context))
            swing = 1 - round(gp[0])
            discrete_state.set_value(0, np.concatenate([self.ankle_position(sv, swing), [1.0]]))

    def placement(self, sv, stance: int, target: np.ndarray, com: np.ndarray, com_v: np.ndarray) -> np.ndarray:
        """World position of the foot-placement target on the floor (z = 0)."""
        cfg = self._cfg
        yaw = heading_of(sv.R[self.skeleton.root_body])
        Rh = yaw_matrix(yaw)
        v = Rh.T @ com_v
        h = max(float(com[2] - sv.p[self._feet[stance]][2]), 0.1)
        d = ipm_step(v[:2], h)
        sag = cfg.sagittal_gain * d[0] - cfg.alpha * target[0]
        cor = cfg.coronal_gain * d[1] - cfg.alpha_coronal * target[1]
        outward = -1.0 if stance == 0 else 1.0  # the swing foot is right of the COM in left stance
        cor = cor + outward * 0.5 * target[2]
        sag = clamp(sag, *cfg.sagittal_limits)
        cor_out = clamp(outward * cor, *cfg.coronal_limits)
        offset = Rh @ np.array([sag, outward * cor_out, 0.0])
        return np.array([com[0] + offset[0], com[1] + offset[1], 0.0])

    def evaluate(
        self, sensors: np.ndarray, gait_phase: np.ndarray, target: np.ndarray, lift_off: np.ndarray, profile: np.ndarray | None = None
    ) -> np.ndarray:
        sv = self._sl.unpack(sensors)
        stance = round(gait_phase[0])
        phi = clamp(gait_phase[1], 0.0, 1.0)
        dt = 1e-3
        out = np.zeros(SWING_FOOT_TARGET_SIZE)
        positions = []
        # Now, and 1 ms ahead with the COM moved by its velocity: the target's velocity.
        for k, (ph, com) in enumerate(((phi, sv.com), (min(phi + dt / self._T, 1.0), sv.com + sv.com_velocity * dt))):
            P = self.placement(sv, stance, target, com, sv.com_velocity)
            s = float(self._ref.swing_horizontal.catmull_rom(ph)[0]) if profile is None else float(profile[2 * k + 1])
            h = float(self._ref.swing_height.catmull_rom(ph)[0]) if profile is None else float(profile[2 * k])
            xy = (1.0 - s) * lift_off[:2] + s * P[:2]
            positions.append(np.array([xy[0], xy[1], self._rest_height + h]))
        out[:3] = positions[0]
        out[3:] = (positions[1] - positions[0]) / dt
        return out

    def _calc(self, context: Context, output: BasicVector) -> None:
        x = context.get_discrete_state(0).get_value()
        sensors = self._sensors.Eval(context)
        gp = self._phase.Eval(context)
        lift_off = x[:3]
        if x[3] < 0.5 or gp[3] > 0.5:
            lift_off = self.ankle_position(self._sl.unpack(sensors), 1 - round(gp[0]))
        profile = self._swing_ref.Eval(context) if self.has_input(self._swing_ref, context) else None
        output.SetFromVector(self.evaluate(sensors, gp, self._target.Eval(context), lift_off, profile))


def make_linear_ipm(config: LinearIpm, ctx: BuildContext) -> LinearIpmSystem:
    ref = CompiledReference(scenario_reference(ctx, override=config.reference))
    return LinearIpmSystem(ctx.plant, ctx.model, config, ref, skeleton=ctx.skeleton)


REGISTRY.add(LinearIpm, make_linear_ipm)
