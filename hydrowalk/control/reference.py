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
(``knot_values``) without touching the structure. ``ReferenceStack`` stacks several
references of one structure (the combiner's grid) so a weighted blend of all of them
is one compiled call; scalar-phase evaluation runs in numba kernels.
"""

import dataclasses
import math
from pathlib import Path

import numpy as np

from hydrowalk._jit import njit
from hydrowalk.control.rotations import axis_angle_to_matrix3, matmul3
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
    try:
        a = np.asarray(knots, float) if knots else np.zeros((0, 2))
    except (TypeError, ValueError):  # ragged rows
        a = np.zeros((0, 3))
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
        if isinstance(t, (float, int)):
            out = np.empty(len(self.rows))
            catmull_rom_rows(self.x, self.coef, self.x0, self.inv_span, float(t), out)
            return out
        seg, s = self._segment(t)
        c = self.coef[self.rows, seg]
        return c[:, 0] + s * (c[:, 1] + s * (c[:, 2] + s * c[:, 3]))

    def linear(self, t: np.ndarray | float) -> np.ndarray:
        """Piecewise-linear values of every curve at ``t``, held outside the knots."""
        if len(self.rows) == 0:
            return np.zeros(0)
        if isinstance(t, (float, int)):
            out = np.empty(len(self.rows))
            linear_rows(self.x, self.lin, self.x0, self.inv_span, float(t), out)
            return out
        seg, s = self._segment(t)
        c = self.lin[self.rows, seg]
        return c[:, 0] + s * c[:, 1]


@njit
def _segment_of(x: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, i: int, t: float) -> tuple[int, float]:
    """Segment of curve ``i`` holding ``t`` (the count of its knots <= t) and the parameter s in it."""
    seg = 0
    for k in range(x.shape[1]):
        if x[i, k] <= t:
            seg += 1
    return seg, (t - x0[i, seg]) * inv_span[i, seg]


@njit
def catmull_rom_row(x: np.ndarray, coef: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, i: int, t: float) -> float:
    """``KnotTable.catmull_rom`` of curve ``i`` at scalar ``t`` (the table's arrays passed in)."""
    seg, s = _segment_of(x, x0, inv_span, i, t)
    c = coef[i, seg]
    return c[0] + s * (c[1] + s * (c[2] + s * c[3]))


@njit
def linear_row(x: np.ndarray, lin: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, i: int, t: float) -> float:
    """``KnotTable.linear`` of curve ``i`` at scalar ``t``."""
    seg, s = _segment_of(x, x0, inv_span, i, t)
    return lin[i, seg, 0] + s * lin[i, seg, 1]


@njit
def catmull_rom_rows(x: np.ndarray, coef: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, t: float, out: np.ndarray) -> None:
    for i in range(x.shape[0]):
        out[i] = catmull_rom_row(x, coef, x0, inv_span, i, t)


@njit
def linear_rows(x: np.ndarray, lin: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, t: float, out: np.ndarray) -> None:
    for i in range(x.shape[0]):
        out[i] = linear_row(x, lin, x0, inv_span, i, t)


def catmull_rom(knots: list[list[float]] | np.ndarray, t: float) -> float:
    """One curve at one phase (convenience for tests and tools)."""
    return float(KnotTable([np.asarray(knots, float)]).catmull_rom(t)[0])


MIRROR = np.diag([1.0, -1.0, 1.0])


def mirror_rotations(R: np.ndarray) -> np.ndarray:
    """Mirror rotations (n, 3, 3) through the sagittal (x-z) plane: M R M, M = diag(1, -1, 1).
    A rotation vector (wx, wy, wz) becomes (-wx, wy, -wz)."""
    return MIRROR @ R @ MIRROR


class CompiledReference:
    """A reference controller as flat arrays: evaluate all roles at a phase at once.

    The arrays are fixed at construction (the compiled evaluation keeps its own stack of
    them): to change knot values, compile a new one from the modified ``ReferenceController``.
    """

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

        self._stack = ReferenceStack([self])
        self._one = np.ones(1)

    def component_angles(self, phi: float, d: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Angle of every component at phase ``phi`` with left-stance d, v (sagittal, coronal)."""
        return self._stack.blend_angles(self._one, phi, d, v)

    def component_angles_numpy(self, phi: float, d: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``component_angles`` in batched numpy (the reference of the kernel, for tests)."""
        base = self.knots.catmull_rom(np.array(phi)) * self.v_scale.linear(np.array(v[0]))
        dd = np.minimum(np.maximum(d[self.fb_axis], self.fb_lim[:, 0]), self.fb_lim[:, 1])
        vv = np.minimum(np.maximum(v[self.fb_axis], self.fb_lim[:, 2]), self.fb_lim[:, 3])
        return base + self.fb[:, 0] * dd + self.fb[:, 1] * vv

    def role_rotations(self, phi: float, d: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(n_roles, 3, 3) target rotations of every role, written for left stance."""
        return self.compose(self.component_angles(phi, d, v))

    def compose(self, angles: np.ndarray) -> np.ndarray:
        """(n_roles, 3, 3) role rotations from component ``angles``: R = R_n ... R_1 per role."""
        out = np.empty((len(ROLES), 3, 3))
        compose_roles(self.axes, np.ascontiguousarray(angles, dtype=float), self.comp_slot, out)
        return out

    def strengths(self, phi: float) -> np.ndarray:
        return self.strength.catmull_rom(phi)

    def knot_values(self) -> np.ndarray:
        """All component knot values, flattened in file order (for blending or optimizing)."""
        return (
            np.concatenate([self.knots.y[i, : self.knots.count[i]] for i in range(self.n_components)]) if self.n_components else np.zeros(0)
        )


class ReferenceStack:
    """Several compiled references of one structure (a combiner's grid) as one set of padded arrays.

    Row ``k * n_components + c`` of ``knots`` / ``v_scale`` is component c of reference k;
    rows 2k, 2k + 1 of ``swing`` are reference k's swing-foot height and horizontal curves.
    A weighted blend of all references is then one kernel call.
    """

    def __init__(self, refs: list["CompiledReference"]) -> None:
        n = refs[0].n_components
        self.n_refs, self.n_components = len(refs), n

        def curves(table: KnotTable) -> list[np.ndarray]:
            return [np.column_stack([table.x[i, : table.count[i]], table.y[i, : table.count[i]]]) for i in range(len(table.count))]

        self.knots = KnotTable([c for r in refs for c in curves(r.knots)])
        self.v_scale = KnotTable([c for r in refs for c in curves(r.v_scale)])
        self.swing = KnotTable([c for r in refs for c in curves(r.swing_height) + curves(r.swing_horizontal)])
        self.fb = np.ascontiguousarray(np.concatenate([r.fb for r in refs]).reshape(-1, 2))
        self.fb_axis = np.concatenate([r.fb_axis for r in refs]).astype(np.int64)
        self.fb_lim = np.ascontiguousarray(np.concatenate([r.fb_lim for r in refs]).reshape(-1, 4))

    def blend_angles(self, weights: np.ndarray, phi: float, d: np.ndarray, v: np.ndarray) -> np.ndarray:
        """sum_k w_k (component angles of reference k at ``phi`` with left-stance d, v)."""
        out = np.zeros(self.n_components)
        k, vs = self.knots, self.v_scale
        blend_component_angles(
            weights, float(phi), float(d[0]), float(d[1]), float(v[0]), float(v[1]),
            k.x, k.coef, k.x0, k.inv_span, vs.x, vs.lin, vs.x0, vs.inv_span, self.fb, self.fb_axis, self.fb_lim, out,
        )  # fmt: skip
        return out

    def blend_swing(self, weights: np.ndarray, phi0: float, phi1: float) -> np.ndarray:
        """sum_k w_k [h_k(phi0), s_k(phi0), h_k(phi1), s_k(phi1)] (swing height h, horizontal fraction s)."""
        out = np.zeros(4)
        t = self.swing
        blend_swing_curves(weights, float(phi0), float(phi1), t.x, t.coef, t.x0, t.inv_span, out)
        return out


@njit
def blend_component_angles(
    weights: np.ndarray,
    phi: float,
    d0: float,
    d1: float,
    v0: float,
    v1: float,
    kx: np.ndarray,
    kcoef: np.ndarray,
    kx0: np.ndarray,
    kinv: np.ndarray,
    vx: np.ndarray,
    vlin: np.ndarray,
    vx0: np.ndarray,
    vinv: np.ndarray,
    fb: np.ndarray,
    fb_axis: np.ndarray,
    fb_lim: np.ndarray,
    out: np.ndarray,
) -> None:
    """``out`` += sum over references k with w_k > 0 of w_k (base angle x v-scale + cd d + cv v), per component."""
    n = out.shape[0]
    for k in range(weights.shape[0]):
        if not weights[k] > 0.0:
            continue
        for c in range(n):
            i = k * n + c
            base = catmull_rom_row(kx, kcoef, kx0, kinv, i, phi) * linear_row(vx, vlin, vx0, vinv, i, v0)
            d = d0 if fb_axis[i] == 0 else d1
            v = v0 if fb_axis[i] == 0 else v1
            dd = min(max(d, fb_lim[i, 0]), fb_lim[i, 1])
            vv = min(max(v, fb_lim[i, 2]), fb_lim[i, 3])
            out[c] += weights[k] * (base + fb[i, 0] * dd + fb[i, 1] * vv)


@njit
def blend_swing_curves(
    weights: np.ndarray, phi0: float, phi1: float, x: np.ndarray, coef: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, out: np.ndarray
) -> None:
    for k in range(weights.shape[0]):
        if not weights[k] > 0.0:
            continue
        w = weights[k]
        out[0] += w * catmull_rom_row(x, coef, x0, inv_span, 2 * k, phi0)
        out[1] += w * catmull_rom_row(x, coef, x0, inv_span, 2 * k + 1, phi0)
        out[2] += w * catmull_rom_row(x, coef, x0, inv_span, 2 * k, phi1)
        out[3] += w * catmull_rom_row(x, coef, x0, inv_span, 2 * k + 1, phi1)


@njit
def compose_roles(axes: np.ndarray, angles: np.ndarray, comp_slot: np.ndarray, out: np.ndarray) -> None:
    """``out`` (n_roles, 3, 3): per role the product R_n ... R_1 of its components' rotations
    (``comp_slot[role, k]`` = k-th component, -1 = none), each about ``axes[c]`` by ``angles[c]``."""
    Rc = np.empty((max(axes.shape[0], 1), 3, 3))
    for c in range(axes.shape[0]):
        axis_angle_to_matrix3(axes[c, 0] * angles[c], axes[c, 1] * angles[c], axes[c, 2] * angles[c], Rc[c])
    tmp = np.empty((3, 3))
    for r in range(comp_slot.shape[0]):
        R = out[r]
        R[:, :] = 0.0
        R[0, 0] = R[1, 1] = R[2, 2] = 1.0
        for k in range(comp_slot.shape[1]):
            c = comp_slot[r, k]
            if c >= 0:
                matmul3(Rc[c], R, tmp)
                R[:, :] = tmp


def scenario_reference_path(ctx, index: int = 0, override: str = "") -> Path:
    """Path of the scenario's ``index``-th reference controller (or ``override`` when given)."""
    from hydrowalk.scenario import resolve_resource

    source = Path(getattr(ctx.scenario, "source", "") or ".")
    if override:
        return resolve_resource(override, "controllers", relative_to=source)
    names = list(getattr(ctx.scenario, "controllers", []) or [])
    if len(names) <= index:
        raise ConfigError(
            f"{ctx.source}: blocks.{ctx.slot}: needs a reference controller; list one under 'controllers:' (e.g. bip_walk_simbicon)"
        )
    return resolve_resource(names[index], "controllers", relative_to=source)


def scenario_reference(ctx, index: int = 0, override: str = "") -> ReferenceController:
    """The scenario's reference controller, loaded and validated."""
    return load_reference(scenario_reference_path(ctx, index, override))
