"""Solid primitives in a body frame, shared by the model, the visuals and the liquid.

Each shape is a typed YAML node (``!Sphere {...}``) so a character file lists a
body's volume as ``volume: [!Capsule {a: [...], b: [...], radius: 0.05}]``.
All lengths are metres, expressed in the body frame (origin at the body's COM,
Drake axes: x forward, y left, z up in the zero pose).
"""


import dataclasses
import math
from typing import Union

import numpy as np


@dataclasses.dataclass
class Sphere:
    center: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    """Centre in the body frame [m]."""
    radius: float = 0.05
    """Radius [m]."""

    def volume(self) -> float:
        return 4.0 / 3.0 * math.pi * self.radius**3


@dataclasses.dataclass
class _AxialSolid:
    """A solid of revolution about the segment from ``a`` to ``b``."""

    a: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    """First end of the axis segment in the body frame: a capsule's first cap centre, a cylinder's first face centre [m]."""
    b: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, -0.1])
    """Second end of the axis segment in the body frame [m]."""
    radius: float = 0.05
    """Radius about the axis (a capsule's caps have the same radius) [m]."""

    def length(self) -> float:
        return float(np.linalg.norm(np.subtract(self.b, self.a)))


@dataclasses.dataclass
class Capsule(_AxialSolid):
    """A cylinder of length |b - a| with a hemispherical cap of the same radius on each end."""

    def volume(self) -> float:
        r = self.radius
        return math.pi * r * r * self.length() + 4.0 / 3.0 * math.pi * r**3


@dataclasses.dataclass
class Cylinder(_AxialSolid):
    """A cylinder whose flat faces are centred on ``a`` and ``b``."""

    def volume(self) -> float:
        return math.pi * self.radius**2 * self.length()


@dataclasses.dataclass
class Box:
    center: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    """Centre in the body frame [m]."""
    size: list[float] = dataclasses.field(default_factory=lambda: [0.1, 0.1, 0.1])
    """Full edge lengths along the box's own x, y, z axes [m]."""
    rpy: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    """Orientation of the box axes in the body frame, roll-pitch-yaw [rad]."""

    def volume(self) -> float:
        return float(np.prod(self.size))


@dataclasses.dataclass
class Ellipsoid:
    center: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    """Centre in the body frame [m]."""
    radii: list[float] = dataclasses.field(default_factory=lambda: [0.1, 0.1, 0.1])
    """Semi-axes along the ellipsoid's own x, y, z axes [m]."""
    rpy: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    """Orientation of the ellipsoid axes in the body frame, roll-pitch-yaw [rad]."""

    def volume(self) -> float:
        return 4.0 / 3.0 * math.pi * float(np.prod(self.radii))


@dataclasses.dataclass
class Mesh:
    """A closed triangle surface (a solid): vertices and outward-wound faces in the body frame.

    Faces list vertex indices counter-clockwise seen from outside. Meshes and convex
    hulls read from a SceneGraph become this shape (``hydrowalk.liquid.scene_geometry``).
    """

    vertices: list[list[float]] = dataclasses.field(default_factory=list)
    """Vertex positions in the body frame [m]."""
    faces: list[list[int]] = dataclasses.field(default_factory=list)
    """Triangles as three vertex indices each, outward normal by the right-hand rule."""

    def triangles(self) -> np.ndarray:
        """Corner positions, faces x 3 corners x 3 [m]."""
        return np.asarray(self.vertices, float)[np.asarray(self.faces, dtype=np.int64)]

    def volume(self) -> float:
        t = self.triangles()
        return float(np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])).sum() / 6.0)

    def centroid(self) -> np.ndarray:
        t = self.triangles()
        signed = np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])) / 6.0
        return (signed[:, None] * t.sum(axis=1)).sum(axis=0) / (4.0 * signed.sum())


Shape = Union[Sphere, Capsule, Cylinder, Box, Ellipsoid, Mesh]  # noqa: UP007 - typing.Union is what yaml_load_typed reads
SHAPE_TYPES: tuple[type, ...] = (Sphere, Capsule, Cylinder, Box, Ellipsoid, Mesh)


def rotation_from_rpy(rpy: list[float]) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll), the convention of Drake's RollPitchYaw."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def contains(shape: Shape, points: np.ndarray) -> np.ndarray:
    """Boolean mask of which points (N x 3, body frame) lie inside ``shape``."""
    p = np.asarray(points, dtype=float)
    if isinstance(shape, Sphere):
        return np.sum((p - shape.center) ** 2, axis=1) <= shape.radius**2
    if isinstance(shape, (Capsule, Cylinder)):
        a, b = np.asarray(shape.a, float), np.asarray(shape.b, float)
        axis = b - a
        length2 = float(axis @ axis)
        t = (p - a) @ axis / length2
        if isinstance(shape, Capsule):
            closest = a + np.clip(t, 0.0, 1.0)[:, None] * axis
            return np.sum((p - closest) ** 2, axis=1) <= shape.radius**2
        radial = p - (a + t[:, None] * axis)
        return (t >= 0.0) & (t <= 1.0) & (np.sum(radial**2, axis=1) <= shape.radius**2)
    if isinstance(shape, Box):
        local = (p - shape.center) @ rotation_from_rpy(shape.rpy)
        return np.all(np.abs(local) <= 0.5 * np.asarray(shape.size), axis=1)
    if isinstance(shape, Ellipsoid):
        local = (p - shape.center) @ rotation_from_rpy(shape.rpy)
        return np.sum((local / np.asarray(shape.radii)) ** 2, axis=1) <= 1.0
    if isinstance(shape, Mesh):
        return _winding_number(shape.triangles(), p) > 0.5
    raise TypeError(f"unknown shape {type(shape).__name__}")


def bounding_radius(shape: Shape) -> tuple[np.ndarray, float]:
    """A sphere (centre, radius) in the body frame that encloses ``shape``."""
    if isinstance(shape, Sphere):
        return np.asarray(shape.center, float), shape.radius
    if isinstance(shape, (Capsule, Cylinder)):
        a, b = np.asarray(shape.a, float), np.asarray(shape.b, float)
        half = 0.5 * np.linalg.norm(b - a)
        return 0.5 * (a + b), float(half + shape.radius if isinstance(shape, Capsule) else math.hypot(half, shape.radius))
    if isinstance(shape, Box):
        return np.asarray(shape.center, float), 0.5 * float(np.linalg.norm(shape.size))
    if isinstance(shape, Ellipsoid):
        return np.asarray(shape.center, float), float(max(shape.radii))
    if isinstance(shape, Mesh):
        v = np.asarray(shape.vertices, float)
        centre = 0.5 * (v.min(axis=0) + v.max(axis=0))
        return centre, float(np.linalg.norm(v - centre, axis=1).max())
    raise TypeError(f"unknown shape {type(shape).__name__}")


def _winding_number(triangles: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Generalized winding number of a closed triangle surface at each point (1 inside, 0 outside)."""
    total = np.zeros(len(points))
    for start in range(0, len(triangles), 256):
        t = triangles[start : start + 256]
        a = t[None, :, 0] - points[:, None]
        b = t[None, :, 1] - points[:, None]
        c = t[None, :, 2] - points[:, None]
        la, lb, lc = (np.linalg.norm(x, axis=2) for x in (a, b, c))
        numerator = np.einsum("pti,pti->pt", a, np.cross(b, c))
        denominator = la * lb * lc + np.einsum("pti,pti->pt", a, b) * lc + np.einsum("pti,pti->pt", b, c) * la
        denominator += np.einsum("pti,pti->pt", c, a) * lb
        total += 2.0 * np.arctan2(numerator, denominator).sum(axis=1)
    return total / (4.0 * math.pi)
