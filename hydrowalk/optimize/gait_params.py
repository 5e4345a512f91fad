"""Reference gait <-> parameter vector: which knots CMA-ES may move, and writing the result.

The paper optimizes the key points of the pelvis, the lower back (L1), the stance
ankle, the swing ankle, the stance knee and the swing foot. Here the free parameters
are the knot *values* (angles, swing-foot heights) of the chosen trajectories in file
order; knot phases, axes, feedback and gains stay as in the starting reference.
"""

import copy
import dataclasses
from pathlib import Path

import numpy as np
import yaml

from hydrowalk.control.reference import ROLES, ReferenceController
from hydrowalk.control.reference_set import ReferenceVariant
from hydrowalk.errors import ConfigError

PAPER_ROLES = ["root", "pelvis_torso", "stance_ankle", "swing_ankle", "stance_knee"]


@dataclasses.dataclass
class FreeKnots:
    """Which knots of a reference controller are free parameters."""

    roles: list[str] = dataclasses.field(default_factory=lambda: list(PAPER_ROLES))
    """Trajectories (by role) whose knot angles are free (paper: pelvis, back, stance ankle, swing ankle, stance knee)."""
    swing_foot_height: bool = True
    """Free swing-foot height knots (the paper's swing foot)."""
    swing_foot_horizontal: bool = False
    """Free swing-foot horizontal-progress knots."""
    angle_bound: float = 0.5
    """Each free angle stays within +- this of its starting value [rad]."""
    height_bounds: list[float] = dataclasses.field(default_factory=lambda: [-0.05, 0.6])
    """Absolute bounds of swing-foot height knots [m] (slightly below 0 lets a step aim into the floor to land)."""


def _check(free: FreeKnots, where: str) -> None:
    for role in free.roles:
        if role not in ROLES:
            raise ConfigError(f"{where}: free.roles: {role!r}; allowed: {', '.join(ROLES)}")


def _slots(ref: ReferenceController, free: FreeKnots) -> list[tuple[str, int, int, int]]:
    """(kind, trajectory index, component index, knot index) for every free value, in vector order."""
    slots = []
    for ti, traj in enumerate(ref.trajectories):
        if traj.joint in free.roles:
            for ci, comp in enumerate(traj.components):
                slots.extend(("angle", ti, ci, ki) for ki in range(len(comp.knots)))
    if free.swing_foot_height:
        slots.extend(("height", -1, -1, ki) for ki in range(len(ref.swing_foot.height)))
    if free.swing_foot_horizontal:
        slots.extend(("horizontal", -1, -1, ki) for ki in range(len(ref.swing_foot.horizontal)))
    return slots


def parameter_vector(ref: ReferenceController, free: FreeKnots, where: str = "optimization") -> np.ndarray:
    _check(free, where)
    out = []
    for kind, ti, ci, ki in _slots(ref, free):
        if kind == "angle":
            out.append(ref.trajectories[ti].components[ci].knots[ki][1])
        elif kind == "height":
            out.append(ref.swing_foot.height[ki][1])
        else:
            out.append(ref.swing_foot.horizontal[ki][1])
    return np.asarray(out, dtype=float)


def with_parameters(ref: ReferenceController, free: FreeKnots, x: np.ndarray) -> ReferenceController:
    """A copy of ``ref`` with the free knot values replaced by ``x``."""
    slots = _slots(ref, free)
    if len(x) != len(slots):
        raise ValueError(f"parameter vector has {len(x)} values; this reference has {len(slots)} free knots")
    out = copy.deepcopy(ref)
    for value, (kind, ti, ci, ki) in zip(np.asarray(x, float), slots, strict=True):
        if kind == "angle":
            out.trajectories[ti].components[ci].knots[ki][1] = float(value)
        elif kind == "height":
            out.swing_foot.height[ki][1] = float(value)
        else:
            out.swing_foot.horizontal[ki][1] = float(value)
    return out


def bounds(ref: ReferenceController, free: FreeKnots) -> tuple[np.ndarray, np.ndarray]:
    x0 = parameter_vector(ref, free)
    lo, hi = x0 - free.angle_bound, x0 + free.angle_bound
    for i, (kind, *_rest) in enumerate(_slots(ref, free)):
        if kind == "height":
            lo[i], hi[i] = free.height_bounds
        elif kind == "horizontal":
            lo[i], hi[i] = -0.2, 1.2
    return lo, hi


def _strip(value):
    if isinstance(value, dict):
        return {k: _strip(v) for k, v in value.items() if v is not None and v != []}
    if isinstance(value, list):
        return [_strip(v) for v in value]
    return value


def reference_to_yaml(ref: ReferenceController, header: str = "") -> str:
    """The reference in the controllers/*.yaml format (floats written exactly)."""
    data = _strip(dataclasses.asdict(ref))
    data.setdefault("swing_foot", dataclasses.asdict(ref.swing_foot))
    return _yaml_document(data, header)


def _yaml_document(data: dict, header: str = "") -> str:
    """``data`` as YAML (floats written exactly) below ``header`` as comment lines."""
    body = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=200)
    return "".join(f"# {line}\n" for line in header.splitlines()) + body


def _write_atomically(path: Path, text: str) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


def write_reference(ref: ReferenceController, path: Path, header: str = "") -> None:
    _write_atomically(path, reference_to_yaml(ref, header))


def variant_of(ref: ReferenceController, roles: set[str], speed: float, water_height: float) -> ReferenceVariant:
    """The roles ``roles`` and the swing foot of a complete reference, as a variant of the standard
    (what ``!ReferenceCombiner`` reads from ``controllers/walk_v*_h*.yaml``)."""
    return ReferenceVariant(
        name=ref.name,
        description=ref.description,
        source=ref.source,
        speed=speed,
        water_height=water_height,
        trajectories=[copy.deepcopy(t) for t in ref.trajectories if t.joint in roles],
        swing_foot=copy.deepcopy(ref.swing_foot),
    )


def write_variant(variant: ReferenceVariant, path: Path, header: str = "") -> None:
    _write_atomically(path, _yaml_document(_strip(dataclasses.asdict(variant)), header))
