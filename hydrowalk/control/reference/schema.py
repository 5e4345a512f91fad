"""The reference-controller file format: its dataclasses, checks and loading (schema in the package docstring)."""

import dataclasses
import math
from pathlib import Path

import numpy as np

from hydrowalk.errors import ConfigError
from hydrowalk.model.control_map import load_character_control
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

CHARACTER_CONTROL = load_character_control()
"""The Bip's controller map (``hydrowalk/model/bip_control.yaml``): roles, mirror map, soles."""
ROLE_JOINTS_LEFT_STANCE = CHARACTER_CONTROL.roles_left_stance
"""Which joint each role drives while the left leg is the stance leg."""


def role_joint(role: str, stance: int) -> str:
    """Joint name of ``role`` for stance 0 (left) or 1 (right, the mirror image)."""
    return CHARACTER_CONTROL.role_joint(role, stance)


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
