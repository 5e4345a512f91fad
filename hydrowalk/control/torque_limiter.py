"""``!TorqueLimiter``: sum the torque contributions, clamp to the effort limits, hold at 1 kHz.

Inputs ``pd_torque``, ``compensation_torque`` and ``velocity_torque`` (generalized
forces, size nv; the last two optional) are summed (and, with a gait-initiation block,
blended with its ``start_torque`` by its ``start_weight`` w: (1 - w) sum + w start)
and clamped per joint DOF to the
character's effort limits (hips and knees 200 N m, others 100 N m: bip.yaml). The
result is latched every ``period`` seconds (a zero-order hold in discrete state), so
the controller blocks upstream are evaluated once per period, not once per plant
step. The floating base always gets zero.

Also outputs ``saturation``: per joint DOF, 1 where the last latched sum hit its limit.

With ``keep_cop_in_sole`` (the paper's section 8.3: "a local feedback control on the
stance ankle to ensure a full contact"), each loaded foot's ankle pitch and roll torques are
then bounded so that its centre of pressure stays ``cop_margin`` inside the sole. The sole is
the rectangle spanned by the foot's and toes' contact spheres (foot frame, zero pose). The
CoP a torque would give is predicted from the measured one (``sensors``' ``foot_cop``, the
result of the torque applied last tick) and the foot's statics: with load F, a change dτ of
the ankle pitch torque moves the CoP forward by dτ / F, one of the roll torque sideways by
dτ / F. A foot already on an edge gets its torque moved back until the CoP is inside again,
which is what keeps the sole flat and its yaw friction whole. Only with ``period`` > 0 (the
latched torque is the last applied one).

With ``friction_share`` s > 0 (a friction-cone bound), the stance hip's torque about the horizontal
axis across the heading is bounded so that the forward friction it asks of the stance foot stays
within s mu F_z, F_z the foot's measured load and mu the character's friction coefficient
(``friction`` of the character file); the excess is dropped. The friction a hip torque asks comes
from the stance leg's statics (thigh to toes as one body whose inertia and liquid forces are
neglected): about the hip point, tau_hip + sum_b (p_b - p_hip) x m_b g + (c - p_hip) x F = 0,
with c the foot's centre of pressure (``foot_cop``) on its sole and F the ground force, so the
friction along the heading d is F_d = (K . l) / h, K = tau_hip + sum_b (p_b - p_hip) x m_b g +
(c - p_hip) x (0, 0, F_z), l = z x d and h the hip's height above c. The stance is the gait phase's;
a stance foot carrying less than ``friction_min_load`` is left alone
(docs/ROBUSTNESS.md#deep-thick-and-fast-a-friction-cone-bound-on-the-stance-hip).
"""

import dataclasses
import math

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from hydrowalk._jit import njit
from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import GRAVITY, Skeleton
from hydrowalk.errors import ConfigError
from hydrowalk.model.plant import CharacterModel
from hydrowalk.ports import ConnectedInputs
from hydrowalk.registry import REGISTRY


@dataclasses.dataclass
class TorqueLimiter:
    """Sum of torque contributions, clamped to the effort limits, latched every period."""

    period: float = 1e-3
    """Controller period: the torque is held between updates [s] (0 = no latch, every plant step). Default 0.001."""
    limit_scale: float = 1.0
    """Multiplies the character's effort limits [-]. Default 1."""
    keep_cop_in_sole: bool = False
    """Bound each loaded foot's ankle pitch and roll torques so that its centre of pressure stays
    inside the sole (module docstring). Default off: the paper's controller has no such bound."""
    cop_margin: float = 0.01
    """How far inside the sole's edges the centre of pressure is kept [m]. Default 0.01."""
    cop_min_load: float = 30.0
    """Feet carrying less vertical force than this are left alone [N]. Default 30."""
    friction_share: float = 0.0
    """s in the bound |F_d| <= s mu F_z on the forward friction the stance hip's torque asks of the
    stance foot (module docstring) [-]; 0 = off. Default 0: the paper's controller has no such bound."""
    friction_min_load: float = 30.0
    """With ``friction_share``: a stance foot carrying less vertical force than this is left alone [N]. Default 30."""


class TorqueLimiterSystem(ConnectedInputs, LeafSystem):
    """Torque sum + limits + zero-order hold.

    .. pydrake_system::

        name: TorqueLimiter
        input_ports:
        - pd_torque
        - compensation_torque (optional)
        - velocity_torque (optional)
        - start_torque (optional)
        - start_weight (optional)
        - sensors (optional)
        - gait_phase (optional)
        output_ports:
        - applied_generalized_force
        - saturation
    """

    optional_inputs = frozenset({"compensation_torque", "velocity_torque", "start_torque", "start_weight", "sensors", "gait_phase"})

    def __init__(
        self, nv: int, limits: np.ndarray, config: TorqueLimiter, sole: "SoleSupport | None" = None, grip: "StanceGrip | None" = None
    ) -> None:
        super().__init__()
        self._nv = nv
        self._sole = sole
        self._grip = grip
        self._limits = np.asarray(limits, float) * config.limit_scale
        self._inputs = [self.DeclareVectorInputPort(n, nv) for n in ("pd_torque", "compensation_torque", "velocity_torque")]
        # From a gait-initiation block: total = (1 - w) (walking torques) + w start_torque.
        self._start_torque = self.DeclareVectorInputPort("start_torque", nv)
        self._start_weight = self.DeclareVectorInputPort("start_weight", 1)
        tickets = {p.ticket() for p in (*self._inputs, self._start_torque, self._start_weight)}
        if sole is not None or grip is not None:
            self._sensors = self.DeclareVectorInputPort("sensors", (sole or grip).sensors_size)
            tickets.add(self._sensors.ticket())
        if grip is not None:
            self._gait_phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
            tickets.add(self._gait_phase.ticket())
        self._period = config.period
        if config.period > 0:
            self._xd = self.DeclareDiscreteState(2 * nv)
            self.DeclarePeriodicDiscreteUpdateEvent(config.period, 0.0, self._update)
            self.DeclareVectorOutputPort("applied_generalized_force", nv, self._out_latched, prerequisites_of_calc={self.xd_ticket()})
            self.DeclareVectorOutputPort("saturation", nv, self._sat_latched, prerequisites_of_calc={self.xd_ticket()})
        else:
            self.DeclareVectorOutputPort("applied_generalized_force", nv, self._out_direct, prerequisites_of_calc=tickets)
            self.DeclareVectorOutputPort("saturation", nv, self._sat_direct, prerequisites_of_calc=tickets)

    def limited(self, context: Context) -> tuple[np.ndarray, np.ndarray]:
        """(clamped torque sum, 1 where the sum hit its limit) of the current inputs."""
        both = self._limited_both(context)
        return both[: self._nv], both[self._nv :]

    def _limited_both(self, context: Context) -> np.ndarray:
        total = self._total(context)
        if self._grip is not None:
            g, sensors = self._grip, self._sensors.Eval(context)
            stance = round(float(self._gait_phase.Eval(context)[0]))
            bound_stance_friction(
                total, stance, sensors[g.rotations].reshape(-1, 3, 3), sensors[g.positions].reshape(-1, 3), sensors[g.load], sensors[g.cop],
                g.geometry, g.share * g.mu, g.min_load,
            )  # fmt: skip
        if self._sole is not None:  # period > 0 here (sole_support checks), so the latched torque is the last applied one
            sole, sensors = self._sole, self._sensors.Eval(context)
            previous = context.get_discrete_state(0).get_value()[: self._nv]
            keep_cop_in_sole(
                total, previous, sensors[sole.load], sensors[sole.cop], sole.dofs, sole.signs, sole.lower, sole.upper, sole.min_load
            )
        out = np.empty(2 * self._nv)
        limit_torques(total, self._limits, out)
        return out

    def _total(self, context: Context) -> np.ndarray:
        total = np.zeros(self._nv)
        for port in self._inputs:
            if self.has_input(port, context):
                total += port.Eval(context)
        if self.has_input(self._start_weight, context):
            w = float(self._start_weight.Eval(context)[0])
            if w > 0.0:
                total *= 1.0 - w
                total += w * self._start_torque.Eval(context)
        return total

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        discrete_state.set_value(0, self._limited_both(context))

    def warm_up(self, context: Context) -> None:
        """Load the latched torque's kernels (those of ``_update``), its result discarded, so that their
        first use does not fall inside a run's timed loop (the outputs' kernels load with the outputs)."""
        if self._period > 0:
            self._limited_both(context)

    def _out_latched(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state(0).get_value()[: self._nv])

    def _sat_latched(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state(0).get_value()[self._nv :])

    def _out_direct(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(self.limited(context)[0])

    def _sat_direct(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(self.limited(context)[1])


@njit
def limit_torques(total: np.ndarray, limits: np.ndarray, out: np.ndarray) -> None:
    """``out`` = [total clamped to +-limits (floating base 0), 1 where |total| >= limit > 0]."""
    nv = total.shape[0]
    for k in range(nv):
        out[k] = 0.0 if k < 6 else min(max(total[k], -limits[k]), limits[k])
        out[nv + k] = 1.0 if abs(total[k]) >= limits[k] and limits[k] > 0 else 0.0


@njit
def keep_cop_in_sole(
    total: np.ndarray,
    previous: np.ndarray,
    load: np.ndarray,
    cop: np.ndarray,
    dofs: np.ndarray,
    signs: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    min_load: float,
) -> None:
    """Clamp, in place, ``total``'s ankle torques of each foot k with load[k] >= min_load so that the
    predicted CoP, cop[2k + a] + signs[k, a] (tau - previous) / load[k], lies in [lower[a], upper[a]]
    (a = 0: forward x by the pitch DOF dofs[k, 0]; a = 1: sideways y by the roll DOF dofs[k, 1])."""
    for k in range(dofs.shape[0]):
        F = load[k]
        if F < min_load:
            continue
        for a in range(2):
            d, s = dofs[k, a], signs[k, a]
            # tau = previous + F (c_new - cop) / s; s = +-1, so the interval's ends swap with it.
            t_lo = previous[d] + F * (lower[a] - cop[2 * k + a]) * s
            t_hi = previous[d] + F * (upper[a] - cop[2 * k + a]) * s
            if t_lo > t_hi:
                t_lo, t_hi = t_hi, t_lo
            total[d] = min(max(total[d], t_lo), t_hi)


@njit
def stance_leg_friction(
    total: np.ndarray, stance: int, R: np.ndarray, p: np.ndarray, load: np.ndarray, cop: np.ndarray, geometry: tuple
) -> tuple[float, float, float, float, np.ndarray]:
    """(forward friction F_d, the hip's height h above the centre of pressure, l_x, l_y, A) of the
    stance leg's statics under ``total``'s stance hip torque (module docstring); A's rows are the
    world axes of the hip's DOFs. h = 0 where the pelvis has no heading or the hip is not above c.
    ``geometry`` is ``StanceGrip.geometry``."""
    pelvis, hip_in_pelvis, hip_dofs, hip_dof_body, hip_dof_axis, legs, leg_masses, feet, sole_z = geometry
    k = stance
    F = load[k]
    Rp = R[pelvis]
    hip = p[pelvis] + rotate(Rp, hip_in_pelvis[k])
    A = np.empty((3, 3))  # generalized force = A tau
    g = np.empty(3)
    for a in range(3):
        A[a] = rotate(R[hip_dof_body[k, a]], hip_dof_axis[k, a])
        g[a] = total[hip_dofs[k, a]]
    K = solve3(A, g)
    for i in range(legs.shape[1]):
        r = p[legs[k, i]] - hip
        w = leg_masses[k, i] * GRAVITY
        K[0] += -r[1] * w  # r x (0, 0, -w)
        K[1] += r[0] * w
    foot = feet[k]
    c = p[foot] + rotate(R[foot], np.array([cop[2 * k], cop[2 * k + 1], sole_z[k]]))
    r = c - hip
    K[0] += r[1] * F  # r x (0, 0, F)
    K[1] -= r[0] * F
    h = -r[2]
    dx, dy = Rp[0, 0], Rp[1, 0]
    n = math.hypot(dx, dy)
    if h <= 0.0 or n < 1e-9:
        return 0.0, 0.0, 0.0, 0.0, A
    lx, ly = -dy / n, dx / n  # l = z x d
    return (K[0] * lx + K[1] * ly) / h, h, lx, ly, A


@njit
def bound_stance_friction(
    total: np.ndarray, stance: int, R: np.ndarray, p: np.ndarray, load: np.ndarray, cop: np.ndarray, geometry: tuple, limit: float, min_load: float
) -> None:
    """Change, in place, ``total``'s stance hip DOFs so that the forward friction the stance leg's
    statics give (``stance_leg_friction``) lies within +-limit x load[stance]."""
    F = load[stance]
    if F < min_load:
        return
    forward, h, lx, ly, A = stance_leg_friction(total, stance, R, p, load, cop, geometry)
    hip_dofs = geometry[2]
    bound = limit * F
    if h <= 0.0 or abs(forward) <= bound:
        return
    change = (math.copysign(bound, forward) - forward) * h
    for a in range(3):
        total[hip_dofs[stance, a]] += change * (A[a, 0] * lx + A[a, 1] * ly)


@njit
def rotate(R: np.ndarray, v: np.ndarray) -> np.ndarray:
    """R v for a 3 x 3 R."""
    out = np.empty(3)
    for i in range(3):
        out[i] = R[i, 0] * v[0] + R[i, 1] * v[1] + R[i, 2] * v[2]
    return out


@njit
def solve3(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """x with A x = b for a regular 3 x 3 A (Cramer's rule: x = (b0 c0 + b1 c1 + b2 c2) / det A, c the
    cross products of A's other rows)."""
    c = np.empty((3, 3))
    for i in range(3):
        u, v = A[(i + 1) % 3], A[(i + 2) % 3]
        c[i, 0] = u[1] * v[2] - u[2] * v[1]
        c[i, 1] = u[2] * v[0] - u[0] * v[2]
        c[i, 2] = u[0] * v[1] - u[1] * v[0]
    det = A[0, 0] * c[0, 0] + A[0, 1] * c[0, 1] + A[0, 2] * c[0, 2]
    return (b[0] * c[0] + b[1] * c[1] + b[2] * c[2]) / det


@dataclasses.dataclass
class StanceGrip:
    """What ``bound_stance_friction`` needs of the character: the hips' DOFs and axes, the legs'
    bodies and masses, the soles' height in the foot frame, the friction coefficient."""

    sensors_size: int
    rotations: slice
    positions: slice
    load: slice
    cop: slice
    pelvis: int
    hip_in_pelvis: np.ndarray
    hip_dofs: np.ndarray
    hip_dof_body: np.ndarray
    hip_dof_axis: np.ndarray
    legs: np.ndarray
    leg_masses: np.ndarray
    feet: np.ndarray
    sole_z: np.ndarray
    mu: float
    share: float
    min_load: float

    @property
    def geometry(self) -> tuple:
        """The kernels' one argument for the character: pelvis, hip_in_pelvis, hip_dofs, hip_dof_body,
        hip_dof_axis, legs, leg_masses, feet, sole_z."""
        return (
            self.pelvis, self.hip_in_pelvis, self.hip_dofs, self.hip_dof_body, self.hip_dof_axis,
            self.legs, self.leg_masses, self.feet, self.sole_z,
        )  # fmt: skip


def stance_grip(model: CharacterModel, sk: Skeleton, config: TorqueLimiter, where: str = "TorqueLimiter") -> StanceGrip:
    """The legs and soles from the character file (``ConfigError`` naming ``where`` and the key if unusable)."""
    if not (math.isfinite(config.friction_share) and 0 < config.friction_share <= 1):
        raise ConfigError(f"{where}.friction_share: {config.friction_share!r}; allowed: 0 (off) or a share in (0, 1]")
    if not (math.isfinite(config.friction_min_load) and config.friction_min_load > 0):
        raise ConfigError(f"{where}.friction_min_load: {config.friction_min_load!r}; allowed: a finite force > 0 [N]")
    spec = model.spec
    hip_in_pelvis, hip_dofs, legs, masses, feet, sole_z = [], [], [], [], [], []
    for side in ("l", "r"):
        hip = sk.j(f"{side}_hip")
        if sk.joint_types[hip] != "ball" or spec.bodies[sk.parent[hip]].name != spec.root:
            raise ConfigError(f"{where}.friction_share: {side}_hip must be a ball joint on the root body")
        hip_in_pelvis.append(sk.pos_in_parent[hip])
        hip_dofs.append(np.flatnonzero(sk.dof_joint == hip))
        # The leg: every body below the hip.
        leg, frontier = [], [int(sk.child[hip])]
        while frontier:
            b = frontier.pop()
            leg.append(b)
            frontier += [int(sk.child[j]) for j in range(sk.n_joints) if sk.parent[j] == b]
        legs.append(sorted(leg))
        masses.append(sk.masses[sorted(leg)])
        foot = spec.body(f"{side}_foot")
        feet.append(sk.body_index[foot.name])
        sole_z.append(min(float(c.center[2]) - float(c.radius) for c in foot.contact))
    if len({len(leg) for leg in legs}) != 1:
        raise ConfigError(f"{where}.friction_share: the legs must have as many bodies")
    layout = SensorLayout(sk.n_bodies)
    dofs = np.array(hip_dofs, dtype=np.int64)
    return StanceGrip(
        layout.size, layout.rotations, layout.positions, layout.foot_force, layout.foot_cop, sk.body_index[spec.root],
        np.array(hip_in_pelvis), dofs + 6, sk.dof_body[dofs].astype(np.int64), sk.dof_axis[dofs], np.array(legs, dtype=np.int64),
        np.array(masses), np.array(feet, dtype=np.int64), np.array(sole_z), float(spec.friction), config.friction_share,
        config.friction_min_load,
    )  # fmt: skip


@dataclasses.dataclass
class SoleSupport:
    """What ``keep_cop_in_sole`` needs of the character: ankle DOFs, the sign by which each moves
    the CoP, and the sole's rectangle shrunk by the margin."""

    sensors_size: int
    load: slice
    cop: slice
    dofs: np.ndarray
    signs: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    min_load: float


def sole_support(model: CharacterModel, config: TorqueLimiter, where: str = "TorqueLimiter") -> SoleSupport:
    """The feet's soles from the character file (``ConfigError`` naming ``where`` and the key if unusable)."""
    if config.period <= 0:
        raise ConfigError(f"{where}.period: {config.period}; allowed: > 0 with keep_cop_in_sole (it needs the last applied torque)")
    if not (math.isfinite(config.cop_margin) and config.cop_margin >= 0):
        raise ConfigError(f"{where}.cop_margin: {config.cop_margin!r}; allowed: a finite distance >= 0 [m]")
    if not (math.isfinite(config.cop_min_load) and config.cop_min_load > 0):
        raise ConfigError(f"{where}.cop_min_load: {config.cop_min_load!r}; allowed: a finite force > 0 [N]")
    spec = model.spec
    points: list[np.ndarray] = []
    dofs, signs = [], []
    for side in ("l", "r"):
        ankle = spec.joint(f"{side}_ankle")
        if ankle.type != "universal" or abs(abs(ankle.axes[0][1]) - 1) > 1e-9 or abs(abs(ankle.axes[1][0]) - 1) > 1e-9:
            raise ConfigError(f"{where}.keep_cop_in_sole: {side}_ankle must be a universal joint about y (pitch) then x (roll)")
        sl = model.velocity_slice(ankle.name)
        dofs.append([sl.start, sl.start + 1])
        # Statics of a light foot: the CoP moves forward by (pitch moment about y) / F, sideways by -(roll moment about x) / F.
        signs.append([np.sign(ankle.axes[0][1]), -np.sign(ankle.axes[1][0])])
        if side == "l":  # the sole's rectangle from the left foot; the right one is its mirror image (bip.yaml)
            toe = spec.joint("l_toe")
            toes_in_foot = np.asarray(toe.position_in_parent) - np.asarray(toe.position_in_child)
            points += [np.asarray(c.center) for c in spec.body("l_foot").contact]
            points += [toes_in_foot + np.asarray(c.center) for c in spec.body("l_toes").contact]
    xy = np.array(points)[:, :2]
    margin = config.cop_margin
    lower, upper = xy.min(0) + margin, xy.max(0) - margin
    if np.any(lower >= upper):
        raise ConfigError(f"{where}.cop_margin: {margin}; allowed: less than half the sole ({np.ptp(xy, 0).min():.3f} m across)")
    layout = SensorLayout(len(spec.bodies))
    return SoleSupport(
        layout.size, layout.foot_force, layout.foot_cop, np.array(dofs, dtype=np.int64), np.array(signs), lower, upper, config.cop_min_load
    )


def make_torque_limiter(config: TorqueLimiter, ctx: BuildContext) -> TorqueLimiterSystem:
    nv = ctx.plant.num_velocities()
    where = f"{ctx.source}: blocks.{ctx.slot}"
    sole = sole_support(ctx.model, config, where) if config.keep_cop_in_sole else None
    grip = stance_grip(ctx.model, ctx.skeleton or Skeleton(ctx.plant, ctx.model), config, where) if config.friction_share != 0.0 else None
    return TorqueLimiterSystem(nv, ctx.model.effort_limits(nv), config, sole, grip)


REGISTRY.add(TorqueLimiter, make_torque_limiter)
