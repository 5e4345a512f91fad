"""Reference controllers (``controllers/*.yaml``): the project's own gait format.

A reference controller describes one step of a walk, written for **left stance**
(stance leg = left, swing leg = right); the right-stance step is its mirror image
through the sagittal plane (see ``mirror_rotations``). Full documentation with an
example: docs/CONTROL.md. Schema (all angles in rad, phases in [0, 1], Drake axes:
x forward, y left, z up):

- ``step_time`` T [s]; the phase is phi = t / T since the last foot strike.
- ``gains``: per joint (``root`` = the pelvis orientation) ``kp`` [N m/rad], ``kd``
  [N m s/rad] and ``scale`` (per-axis factor on the PD torque, child-body frame).
- ``trajectories``: per *role* (``root``, ``pelvis_torso``, ``torso_head``,
  ``stance_hip``, ``swing_hip``, ``stance_knee``, ...), a list of rotation components
  about fixed axes, each with (phi, angle) knots interpolated by Catmull-Rom splines
  (Cartwheel-3d's variant: tangents (p2 - p0) / 2 on the normalised segment, values
  held outside the knots), optional linear balance feedback (angle += cd d + cv v, d
  and v the COM position relative to the stance foot and the COM velocity along the
  character frame's sagittal or coronal axis) and an optional piecewise-linear scale
  of the base angle over the sagittal COM speed. Components compose in order: the
  later one is applied last, R = R_n ... R_2 R_1. ``frame: character`` targets are
  orientations of the child body in the character (heading) frame; ``frame: local``
  targets are rotations of the child relative to its parent.
- ``swing_foot``: the user-specified swing-foot trajectory: ``height`` knots (ankle
  lift above its flat-foot height [m]) and ``horizontal`` knots (fraction of the way
  from the lift-off position to the foot-placement target).

``CompiledReference`` flattens a file into padded numpy arrays so evaluation at a
phase is vectorized, and so a combiner or optimizer can blend or perturb knot values
(``knot_values``) without touching the structure.
"""

import dataclasses
import math
from pathlib import Path

import numpy as np

from hydrowalk.errors import ConfigError
from hydrowalk.yaml_io import load_typed_file

ROLES = (
    "root",
    "pelvis_torso",
    "torso_head",
    "stance_hip",
    "swing_hip",
    "stance_knee",
    "swing_knee",
    "stance_ankle",
    "swing_ankle",
    "stance_shoulder",
    "swing_shoulder",
    "stance_elbow",
    "swing_elbow",
    "stance_toe",
    "swing_toe",
)
"""Trajectory targets: the pelvis (root) and the joints by stance/swing side."""

ROLE_JOINTS_LEFT_STANCE = {
    "pelvis_torso": "pelvis_torso",
    "torso_head": "torso_head",
    "stance_hip": "l_hip",
    "swing_hip": "r_hip",
    "stance_knee": "l_knee",
    "swing_knee": "r_knee",
    "stance_ankle": "l_ankle",
    "swing_ankle": "r_ankle",
    "stance_shoulder": "l_shoulder",
    "swing_shoulder": "r_shoulder",
    "stance_elbow": "l_elbow",
    "swing_elbow": "r_elbow",
    "stance_toe": "l_toe",
    "swing_toe": "r_toe",
}
"""Which joint each role drives while the left leg is the stance leg."""


def role_joint(role: str, stance: int) -> str:
    """Joint name of ``role`` for stance 0 (left) or 1 (right)."""
    name = ROLE_JOINTS_LEFT_STANCE[role]
    if stance == 1:
        if name.startswith("l_"):
            return "r_" + name[2:]
        if name.startswith("r_"):
            return "l_" + name[2:]
    return name


FRAMES = ("local", "character")
FEEDBACK_AXES = ("sagittal", "coronal")
GAIN_KEYS = (
    "root",
    "pelvis_torso",
    "torso_head",
    "l_shoulder",
    "r_shoulder",
    "l_elbow",
    "r_elbow",
    "l_hip",
    "r_hip",
    "l_knee",
    "r_knee",
    "l_ankle",
    "r_ankle",
    "l_toe",
    "r_toe",
)


@dataclasses.dataclass
class Feedback:
    """Linear balance feedback added to a component's angle: cd * d + cv * v."""

    axis: str = "sagittal"
    """Character-frame axis of d and v: sagittal or coronal."""
    cd: float = 0.0
    """Gain on the COM position relative to the stance foot [rad/m]."""
    cv: float = 0.0
    """Gain on the COM velocity [rad s/m]."""
    d_limits: list[float] = dataclasses.field(default_factory=lambda: [-10.0, 10.0])
    """d is clamped to [min, max] before use [m]."""
    v_limits: list[float] = dataclasses.field(default_factory=lambda: [-10.0, 10.0])
    """v is clamped to [min, max] before use [m/s]."""


@dataclasses.dataclass
class Component:
    """A rotation about a fixed axis whose angle follows (phi, angle) knots."""

    axis: list[float] = dataclasses.field(default_factory=lambda: [0.0, 1.0, 0.0])
    """Unit rotation axis (Drake axes) in the parent frame (local) or the character frame [-]."""
    knots: list[list[float]] = dataclasses.field(default_factory=list)
    """(phi, angle) pairs, phi increasing in [0, 1] [-, rad]."""
    feedback: Feedback | None = None
    """Optional linear balance feedback."""
    v_scale: list[list[float]] = dataclasses.field(default_factory=list)
    """Optional (sagittal COM speed, factor) pairs: the knot angle is multiplied by the
    piecewise-linear factor (held outside the pairs) [m/s, -]; empty = 1."""


@dataclasses.dataclass
class JointTrajectory:
    """Target of one role as a composition of rotation components."""

    joint: str = ""
    """Role: root, pelvis_torso, torso_head, stance_/swing_ hip, knee, ankle, shoulder, elbow, toe."""
    frame: str = "local"
    """local (relative to the parent body) or character (heading frame); root is always character."""
    strength: list[list[float]] = dataclasses.field(default_factory=list)
    """(phi, factor) knots multiplying this joint's PD torque (Catmull-Rom); empty = 1 [-]."""
    components: list[Component] = dataclasses.field(default_factory=list)
    """Rotation components, composed in order (later applied last)."""


@dataclasses.dataclass
class Gains:
    """Constant PD gains of one joint."""

    kp: float = 0.0
    """Stiffness [N m/rad]."""
    kd: float = 0.0
    """Damping [N m s/rad]."""
    scale: list[float] = dataclasses.field(default_factory=lambda: [1.0, 1.0, 1.0])
    """Per-axis factor on the PD torque in the child body frame (x, y, z) [-]."""


@dataclasses.dataclass
class SwingFoot:
    """User-specified swing-foot trajectory over the step."""

    height: list[list[float]] = dataclasses.field(default_factory=lambda: [[0.0, 0.0], [0.5, 0.1], [1.0, 0.0]])
    """(phi, ankle lift above its flat-foot height) knots [-, m]."""
    horizontal: list[list[float]] = dataclasses.field(default_factory=lambda: [[0.0, 0.0], [1.0, 1.0]])
    """(phi, fraction of the way from the lift-off position to the placement target) knots [-, -]."""


@dataclasses.dataclass
class ReferenceController:
    """One reference gait (a step written for left stance, mirrored for right stance)."""

    name: str = ""
    """Short name."""
    description: str = ""
    """One line for people."""
    source: str = ""
    """Where the numbers come from (credit and licence)."""
    step_time: float = 0.7
    """Nominal step time T [s]."""
    gains: dict[str, Gains] = dataclasses.field(default_factory=dict)
    """PD gains per joint name (and ``root``); see GAIN_KEYS."""
    trajectories: list[JointTrajectory] = dataclasses.field(default_factory=list)
    """Targets per role; a role without a trajectory holds the zero rotation."""
    swing_foot: SwingFoot = dataclasses.field(default_factory=SwingFoot)
    """Swing-foot trajectory (used with foot placement and swing IK)."""


def _check_knots(knots: list[list[float]], where: str, phase: bool = True) -> np.ndarray:
    a = np.asarray(knots, float) if knots else np.zeros((0, 2))
    if a.ndim != 2 or a.shape[1] != 2 or not np.all(np.isfinite(a)):
        raise ConfigError(f"{where}: {knots!r} must be a list of [phi, value] pairs of finite numbers")
    if len(a) == 0:
        raise ConfigError(f"{where}: no knots; give at least one [phi, value] pair")
    if phase and (a[:, 0].min() < 0.0 or a[:, 0].max() > 1.0):
        raise ConfigError(f"{where}: phases {a[:, 0].tolist()} must lie in [0, 1]")
    if np.any(np.diff(a[:, 0]) <= 0):
        raise ConfigError(f"{where}: phases {a[:, 0].tolist()} must be strictly increasing")
    return a


def validate_reference(ref: ReferenceController, where: str) -> None:
    """Raise ConfigError (one line: file, key, allowed values) for a bad reference."""
    if not (math.isfinite(ref.step_time) and 0.05 <= ref.step_time <= 5.0):
        raise ConfigError(f"{where}: step_time: {ref.step_time} must be in [0.05, 5] s")
    for key, g in ref.gains.items():
        if key not in GAIN_KEYS:
            raise ConfigError(f"{where}: gains.{key}: unknown joint; allowed: {', '.join(GAIN_KEYS)}")
        if g.kp < 0 or g.kd < 0 or len(g.scale) != 3:
            raise ConfigError(f"{where}: gains.{key}: kp, kd must be >= 0 and scale three numbers")
    missing = [k for k in GAIN_KEYS if k not in ref.gains]
    if missing:
        raise ConfigError(f"{where}: gains: missing {', '.join(missing)}; every joint and root needs kp, kd")
    seen = set()
    for i, t in enumerate(ref.trajectories):
        key = f"trajectories[{i}]"
        if t.joint not in ROLES:
            raise ConfigError(f"{where}: {key}.joint: {t.joint!r}; allowed: {', '.join(ROLES)}")
        if t.joint in seen:
            raise ConfigError(f"{where}: {key}.joint: {t.joint!r} appears twice; give one trajectory per role")
        seen.add(t.joint)
        if t.frame not in FRAMES:
            raise ConfigError(f"{where}: {key}.frame: {t.frame!r}; allowed: {', '.join(FRAMES)}")
        if t.strength:
            _check_knots(t.strength, f"{where}: {key}.strength")
        for c, comp in enumerate(t.components):
            ck = f"{key}.components[{c}]"
            axis = np.asarray(comp.axis, float)
            if axis.shape != (3,) or not np.isclose(np.linalg.norm(axis), 1.0, atol=1e-6):
                raise ConfigError(f"{where}: {ck}.axis: {comp.axis!r} must be a unit 3-vector")
            _check_knots(comp.knots, f"{where}: {ck}.knots")
            if comp.v_scale:
                _check_knots(comp.v_scale, f"{where}: {ck}.v_scale", phase=False)
            if comp.feedback is not None and comp.feedback.axis not in FEEDBACK_AXES:
                raise ConfigError(f"{where}: {ck}.feedback.axis: {comp.feedback.axis!r}; allowed: {', '.join(FEEDBACK_AXES)}")
    _check_knots(ref.swing_foot.height, f"{where}: swing_foot.height")
    _check_knots(ref.swing_foot.horizontal, f"{where}: swing_foot.horizontal")


def load_reference(path: Path | str) -> ReferenceController:
    """Read and validate a reference controller file."""
    ref = load_typed_file(ReferenceController, Path(path))
    validate_reference(ref, str(path))
    return ref


# --- vectorized spline evaluation ---------------------------------------------------


class KnotTable:
    """Padded knot arrays of n curves for vectorized evaluation at one abscissa.

    The Hermite cubic of every segment is precomputed (coefficients in the
    normalised segment parameter s), so an evaluation is one gather and a Horner step.
    """

    def __init__(self, curves: list[np.ndarray]) -> None:
        n = len(curves)
        K = max((len(c) for c in curves), default=1)
        self.count = np.array([len(c) for c in curves], dtype=int)
        self.x = np.full((n, K), np.inf)
        self.y = np.zeros((n, K))
        for i, c in enumerate(curves):
            self.x[i, : len(c)] = c[:, 0]
            self.y[i, : len(c)] = c[:, 1]
            self.y[i, len(c) :] = c[-1, 1] if len(c) else 0.0
        self.rows = np.arange(n)
        self.last = self.count - 1
        # Segment k of a curve spans knots k-1 .. k (k = 1 .. count-1); k = 0 and k = count
        # are the constant holds before the first and after the last knot.
        self.coef = np.zeros((n, K + 1, 4))  # value = c0 + s (c1 + s (c2 + s c3))
        self.x0 = np.zeros((n, K + 1))
        self.inv_span = np.zeros((n, K + 1))
        self.lin = np.zeros((n, K + 1, 2))  # linear: c0 + s c1
        for i, c in enumerate(curves):
            m = len(c)
            if m == 0:
                continue
            self.coef[i, 0, 0] = c[0, 1]
            self.coef[i, m:, 0] = c[-1, 1]
            self.lin[i, 0, 0] = c[0, 1]
            self.lin[i, m:, 0] = c[-1, 1]
            for k in range(1, m):
                p1, p2 = c[k - 1, 1], c[k, 1]
                p0 = c[k - 2, 1] if k >= 2 else p1
                p3 = c[k + 1, 1] if k + 1 < m else p2
                m1, m2 = 0.5 * (p2 - p0), 0.5 * (p3 - p1)
                self.coef[i, k] = [p1, m1, -3 * p1 - 2 * m1 + 3 * p2 - m2, 2 * p1 + m1 - 2 * p2 + m2]
                self.lin[i, k] = [p1, p2 - p1]
                self.x0[i, k] = c[k - 1, 0]
                self.inv_span[i, k] = 1.0 / (c[k, 0] - c[k - 1, 0])

    def _segment(self, t):
        t = np.asarray(t, float)
        seg = np.count_nonzero(self.x <= (t[:, None] if t.ndim else t), axis=1)
        s = (t - self.x0[self.rows, seg]) * self.inv_span[self.rows, seg]
        return seg, s

    def catmull_rom(self, t: np.ndarray | float) -> np.ndarray:
        """Values of every curve at ``t`` (scalar or (n,)): Cartwheel-3d's Catmull-Rom."""
        if len(self.rows) == 0:
            return np.zeros(0)
        seg, s = self._segment(t)
        c = self.coef[self.rows, seg]
        return c[:, 0] + s * (c[:, 1] + s * (c[:, 2] + s * c[:, 3]))

    def linear(self, t: np.ndarray | float) -> np.ndarray:
        """Piecewise-linear values of every curve at ``t``, held outside the knots."""
        if len(self.rows) == 0:
            return np.zeros(0)
        seg, s = self._segment(t)
        c = self.lin[self.rows, seg]
        return c[:, 0] + s * c[:, 1]


def catmull_rom(knots: list[list[float]] | np.ndarray, t: float) -> float:
    """One curve at one phase (convenience for tests and tools)."""
    return float(KnotTable([np.asarray(knots, float)]).catmull_rom(t)[0])


MIRROR = np.diag([1.0, -1.0, 1.0])


def mirror_rotations(R: np.ndarray) -> np.ndarray:
    """Mirror rotations (n, 3, 3) through the sagittal (x-z) plane: M R M, M = diag(1, -1, 1).
    A rotation vector (wx, wy, wz) becomes (-wx, wy, -wz)."""
    return MIRROR @ R @ MIRROR


class CompiledReference:
    """A reference controller as flat arrays: evaluate all roles at a phase at once."""

    def __init__(self, ref: ReferenceController) -> None:
        from hydrowalk.control.skeleton import axis_angle_to_matrix  # noqa: F401  (import check)

        self.ref = ref
        self.step_time = float(ref.step_time)
        comps, role_of, axes, fb, fb_axis, fb_lim, vs_curves, has_vs = [], [], [], [], [], [], [], []
        self.frame = np.zeros(len(ROLES), dtype=int)
        self.frame[ROLES.index("root")] = 1
        strength_curves = [np.array([[0.0, 1.0]]) for _ in ROLES]
        for t in ref.trajectories:
            r = ROLES.index(t.joint)
            if t.joint != "root":
                self.frame[r] = FRAMES.index(t.frame)
            if t.strength:
                strength_curves[r] = np.asarray(t.strength, float)
            for c in t.components:
                comps.append(np.asarray(c.knots, float))
                role_of.append(r)
                axes.append(np.asarray(c.axis, float) / np.linalg.norm(c.axis))
                f = c.feedback
                fb.append([f.cd, f.cv] if f else [0.0, 0.0])
                fb_axis.append(FEEDBACK_AXES.index(f.axis) if f else 0)
                fb_lim.append([*f.d_limits, *f.v_limits] if f else [-10.0, 10.0, -10.0, 10.0])
                vs_curves.append(np.asarray(c.v_scale, float) if c.v_scale else np.array([[0.0, 1.0]]))
                has_vs.append(bool(c.v_scale))
        self.n_components = len(comps)
        self.knots = KnotTable(comps)
        self.role_of = np.array(role_of, dtype=int)
        self.axes = np.array(axes, float).reshape(-1, 3)
        self.fb = np.array(fb, float).reshape(-1, 2)
        self.fb_axis = np.array(fb_axis, dtype=int)
        self.fb_lim = np.array(fb_lim, float).reshape(-1, 4)
        self.v_scale = KnotTable(vs_curves)
        self.strength = KnotTable(strength_curves)
        # comp_slot[role, k]: k-th component of the role (index into components), -1 if none.
        per_role = [[i for i, r in enumerate(role_of) if r == role] for role in range(len(ROLES))]
        depth = max((len(p) for p in per_role), default=0)
        self.comp_slot = np.full((len(ROLES), max(depth, 1)), -1, dtype=int)
        for role, idx in enumerate(per_role):
            self.comp_slot[role, : len(idx)] = idx
        self.has_trajectory = np.array([len(p) > 0 for p in per_role])
        self.swing_height = KnotTable([np.asarray(ref.swing_foot.height, float)])
        self.swing_horizontal = KnotTable([np.asarray(ref.swing_foot.horizontal, float)])

    def component_angles(self, phi: float, d: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Angle of every component at phase ``phi`` with left-stance d, v (sagittal, coronal)."""
        base = self.knots.catmull_rom(phi) * self.v_scale.linear(v[0])
        dd = np.minimum(np.maximum(d[self.fb_axis], self.fb_lim[:, 0]), self.fb_lim[:, 1])
        vv = np.minimum(np.maximum(v[self.fb_axis], self.fb_lim[:, 2]), self.fb_lim[:, 3])
        return base + self.fb[:, 0] * dd + self.fb[:, 1] * vv

    def role_rotations(self, phi: float, d: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(n_roles, 3, 3) target rotations of every role, written for left stance."""
        from hydrowalk.control.skeleton import axis_angle_to_matrix

        angles = self.component_angles(phi, d, v)
        Rc = axis_angle_to_matrix(self.axes * angles[:, None]) if self.n_components else np.zeros((0, 3, 3))
        Rc = np.concatenate([Rc, np.eye(3)[None]], axis=0)  # index -1 -> identity
        R = np.broadcast_to(np.eye(3), (len(ROLES), 3, 3)).copy()
        for k in range(self.comp_slot.shape[1]):
            R = Rc[self.comp_slot[:, k]] @ R
        return R

    def strengths(self, phi: float) -> np.ndarray:
        return self.strength.catmull_rom(phi)

    def knot_values(self) -> np.ndarray:
        """All component knot values, flattened in file order (for blending or optimizing)."""
        return np.concatenate([self.knots.y[i, : self.knots.count[i]] for i in range(self.n_components)]) if self.n_components else np.zeros(0)


def scenario_reference_path(ctx, index: int = 0, override: str = "") -> Path:
    """Path of the scenario's ``index``-th reference controller (or ``override`` when given)."""
    from hydrowalk.scenario import resolve_resource

    source = Path(getattr(ctx.scenario, "source", "") or ".")
    if override:
        return resolve_resource(override, "controllers", relative_to=source)
    names = list(getattr(ctx.scenario, "controllers", []) or [])
    if len(names) <= index:
        raise ConfigError(f"{ctx.source}: blocks.{ctx.slot}: needs a reference controller; list one under 'controllers:' (e.g. bip_walk_simbicon)")
    return resolve_resource(names[index], "controllers", relative_to=source)


def scenario_reference(ctx, index: int = 0, override: str = "") -> ReferenceController:
    """The scenario's reference controller, loaded and validated."""
    return load_reference(scenario_reference_path(ctx, index, override))
