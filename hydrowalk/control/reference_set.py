"""Reference-controller variants (paper 5.1): files that list only what differs from the standard.

A variant (``controllers/walk_v0.7_h0.50.yaml`` and friends) names the condition it was
written for (``speed``, ``water_height``) and lists only the trajectories (whole roles)
and, optionally, the swing-foot trajectory that differ from the *standard* controller
(the scenario's first ``controllers`` entry, e.g. ``bip_walk_simbicon``); everything
else — gains, step time, the other roles — is the standard's. ``merge_variant`` returns
the complete reference.

For blending, every variant must keep the standard's *structure*: for each role the
same rotation components (count and axes) and the same feedback gains; knot phases and
values may differ. Then the blended trajectory f = sum_k w_k f_k is a blend of component
angles at the current phase (exactly what blending knot values does when the phases are
equal, since Catmull-Rom splines are linear in their knot values), and the composition
of the components is the standard's.

Schema of a variant file::

    name: walk_v0.7_h0.50
    description: 0.7 m/s in 0.5 m of water
    speed: 0.7            # target sagittal speed it is written for [m/s]
    water_height: 0.5     # liquid height it is written for [m]
    trajectories:         # whole roles, as in a reference controller (docs/CONTROL.md)
    - joint: root
      components: [...]
    swing_foot: {height: [...], horizontal: [...]}   # optional
"""

import dataclasses
import fnmatch
from pathlib import Path

import numpy as np

from hydrowalk.control.reference import CompiledReference, JointTrajectory, ReferenceController, SwingFoot, validate_reference
from hydrowalk.errors import ConfigError
from hydrowalk.yaml_io import load_typed_file


@dataclasses.dataclass
class ReferenceVariant:
    """A reference controller that lists only the roles that differ from the standard one."""

    name: str = ""
    """Short name. Default empty."""
    description: str = ""
    """One line for people. Default empty."""
    source: str = ""
    """Where the numbers come from. Default empty."""
    speed: float = 0.0
    """Target sagittal speed this variant is written for [m/s]. Default 0."""
    water_height: float = 0.0
    """Liquid height under the character this variant is written for [m]. Default 0."""
    trajectories: list[JointTrajectory] = dataclasses.field(default_factory=list)
    """Roles that replace the standard's (whole roles) [-]. Default none."""
    swing_foot: SwingFoot | None = None
    """Swing-foot trajectory replacing the standard's; null = the standard's. Default null."""


def load_variant(path: Path | str) -> ReferenceVariant:
    return load_typed_file(ReferenceVariant, Path(path))


def merge_variant(standard: ReferenceController, variant: ReferenceVariant, where: str) -> ReferenceController:
    """The complete reference: the standard with the variant's roles and swing foot."""
    replaced = {t.joint: t for t in variant.trajectories}
    trajectories = [replaced.pop(t.joint, t) for t in standard.trajectories]
    trajectories += list(replaced.values())
    merged = dataclasses.replace(
        standard,
        name=variant.name or standard.name,
        description=variant.description or standard.description,
        trajectories=trajectories,
        swing_foot=variant.swing_foot if variant.swing_foot is not None else standard.swing_foot,
    )
    validate_reference(merged, where)
    return merged


def check_same_structure(standard: CompiledReference, other: CompiledReference, where: str) -> None:
    """ConfigError unless ``other`` has the standard's components (roles, axes, feedback) in the same order."""
    from hydrowalk.control.reference import ROLES

    if other.n_components != standard.n_components or np.any(other.role_of != standard.role_of):
        roles = lambda c: sorted({ROLES[r] for r in c.role_of})  # noqa: E731
        raise ConfigError(
            f"{where}: trajectories: components per role differ from the standard {standard.ref.name!r} "
            f"({other.n_components} components on {roles(other)} against {standard.n_components} on {roles(standard)}); "
            "allowed: the standard's components with other knots"
        )
    bad = np.flatnonzero(~np.all(np.isclose(other.axes, standard.axes), axis=1) | ~np.all(np.isclose(other.fb, standard.fb), axis=1))
    if bad.size:
        raise ConfigError(
            f"{where}: trajectories: role {ROLES[standard.role_of[bad[0]]]!r} component axes or feedback differ from the standard's; "
            "allowed: the standard's axes and feedback with other knots"
        )


@dataclasses.dataclass
class ReferenceGrid:
    """Variants on a full (speed x height) grid, compiled."""

    speeds: np.ndarray
    heights: np.ndarray
    compiled: list[list[CompiledReference]]
    """compiled[i][j]: speed i, height j."""
    paths: list[list[Path]]


def find_variant_files(pattern: str, directory: Path | None = None) -> list[Path]:
    """Variant files ``<pattern>.yaml`` among the shipped/checkout controllers (or in ``directory``)."""
    from hydrowalk.scenario import list_resources

    if directory is not None:
        files = sorted(directory.glob("*.yaml"))
    else:
        files = list_resources("controllers")
    return [f for f in files if fnmatch.fnmatch(f.stem, pattern)]


def load_grid(standard: ReferenceController, files: list[Path], where: str) -> ReferenceGrid:
    """Load, merge and check variants; they must cover every (speed, height) pair once."""
    if not files:
        raise ConfigError(f"{where}: no reference variants found; allowed: controllers/<pattern>.yaml files with speed and water_height")
    std = CompiledReference(standard)
    cells: dict[tuple[float, float], tuple[Path, CompiledReference]] = {}
    for f in files:
        variant = load_variant(f)
        merged = merge_variant(standard, variant, str(f))
        compiled = CompiledReference(merged)
        check_same_structure(std, compiled, str(f))
        key = (float(variant.speed), float(variant.water_height))
        if key in cells:
            raise ConfigError(f"{f}: speed {key[0]}, water_height {key[1]} also in {cells[key][0]}; allowed: one file per grid point")
        cells[key] = (f, compiled)
    speeds = np.array(sorted({k[0] for k in cells}))
    heights = np.array(sorted({k[1] for k in cells}))
    missing = [(s, h) for s in speeds for h in heights if (s, h) not in cells]
    if missing:
        s, h = missing[0]
        raise ConfigError(f"{where}: no reference variant for speed {s}, water_height {h}; allowed: a full speed x height grid")
    compiled = [[cells[(s, h)][1] for h in heights] for s in speeds]
    paths = [[cells[(s, h)][0] for h in heights] for s in speeds]
    return ReferenceGrid(speeds, heights, compiled, paths)


def square_law(x: float, knots: np.ndarray) -> tuple[int, float]:
    """Paper 5.1: the segment i with knots[i] <= x <= knots[i+1] and R = ((x - x_i)/(x_{i+1} - x_i))^2;
    clamped outside (R_0 = 0 below the first knot, R_n = 1 above the last). Returns (i, R) with
    f = f_i (1 - R) + f_{i+1} R (i + 1 clipped to the last knot)."""
    n = len(knots)
    if n == 1 or x <= knots[0]:
        return 0, 0.0
    if x >= knots[-1]:
        return n - 2, 1.0
    i = int(np.searchsorted(knots, x, side="right") - 1)
    r = (x - knots[i]) / (knots[i + 1] - knots[i])
    return i, float(r * r)


def grid_weights(speed: float, height: float, speeds: np.ndarray, heights: np.ndarray) -> np.ndarray:
    """(n_speeds, n_heights) weights of the square-law blend over speed and over height (they sum to 1)."""
    w = np.zeros((len(speeds), len(heights)))
    i, rs = square_law(speed, speeds)
    j, rh = square_law(height, heights)
    i1, j1 = min(i + 1, len(speeds) - 1), min(j + 1, len(heights) - 1)
    w[i, j] += (1 - rs) * (1 - rh)
    w[i1, j] += rs * (1 - rh)
    w[i, j1] += (1 - rs) * rh
    w[i1, j1] += rs * rh
    return w


def compose_role_rotations(ref: CompiledReference, angles: np.ndarray) -> np.ndarray:
    """(n_roles, 3, 3) left-stance role rotations from component ``angles`` (the composition of
    ``CompiledReference.role_rotations``, with the angles given instead of evaluated)."""
    return ref.compose(angles)
