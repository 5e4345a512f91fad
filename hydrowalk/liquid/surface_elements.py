"""Surface elements for the drag law (paper section 4, F_D per element), made once per body.

Each shape's surface is cut into patches of about ``element_size`` x ``element_size``:
a patch is a centre on the surface, the outward unit normal there and the patch's
area (patch areas sum to the shape's exact surface area, up to quadrature for the
ellipsoid). Patches whose centre lies inside another shape of the same body are
dropped: that skin is internal and never meets the liquid.

Sampling per shape:

* sphere, capsule caps: bands of equal polar angle, each split into patches of equal
  azimuth; band areas are exact (2 pi r^2 (cos t0 - cos t1)).
* ellipsoid: the same (theta, phi) grid on the unit sphere mapped by the ellipsoid's
  affine map, patch areas by 3 x 3 Gauss quadrature of the surface Jacobian.
* box: a grid on each face; cylinder and capsule side: an axial x azimuthal grid;
  cylinder ends: rings of sectors with exact areas.
* mesh: each triangle split into k x k similar triangles (k from its longest edge),
  exact areas and the face's normal.
"""

import dataclasses
import math

import numpy as np

from hydrowalk.geometry import Box, Capsule, Cylinder, Ellipsoid, Mesh, Shape, Sphere, contains, rotation_from_rpy


@dataclasses.dataclass
class SurfaceElements:
    """Surface patches in a body frame."""

    centres: np.ndarray
    """Patch centres on the surface (N x 3) [m]."""
    normals: np.ndarray
    """Outward unit normals (N x 3)."""
    areas: np.ndarray
    """Patch areas (N) [m^2]."""

    def __len__(self) -> int:
        return len(self.areas)

    @staticmethod
    def concatenate(parts: list["SurfaceElements"]) -> "SurfaceElements":
        if not parts:
            return SurfaceElements(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0))
        return SurfaceElements(
            np.concatenate([p.centres for p in parts]),
            np.concatenate([p.normals for p in parts]),
            np.concatenate([p.areas for p in parts]),
        )

    def select(self, mask: np.ndarray) -> "SurfaceElements":
        return SurfaceElements(self.centres[mask], self.normals[mask], self.areas[mask])


def _count(length: float, element_size: float, minimum: int = 1) -> int:
    return max(minimum, math.ceil(length / element_size - 1e-9))


def _axis_frame(axis: np.ndarray) -> np.ndarray:
    """Columns e1, e2, axis: a right-handed orthonormal frame whose third axis is ``axis``."""
    z = axis / np.linalg.norm(axis)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def _spherical_bands(radius: float, polar_max: float, element_size: float) -> tuple[np.ndarray, np.ndarray]:
    """Unit directions (pole = +z, polar angle in [0, polar_max]) and exact patch areas of a sphere zone."""
    bands = _count(polar_max * radius, element_size, 2 if polar_max > 0.6 * math.pi else 1)
    edges = np.linspace(0.0, polar_max, bands + 1)
    directions, areas = [], []
    for k in range(bands):
        t0, t1 = edges[k], edges[k + 1]
        mid = 0.5 * (t0 + t1)
        count = _count(2.0 * math.pi * radius * math.sin(mid), element_size, 3)
        phi = (np.arange(count) + 0.5 * (1 + k % 2)) * (2.0 * math.pi / count)
        s = math.sin(mid)
        directions.append(np.column_stack([s * np.cos(phi), s * np.sin(phi), np.full(count, math.cos(mid))]))
        areas.append(np.full(count, 2.0 * math.pi * radius**2 * (math.cos(t0) - math.cos(t1)) / count))
    return np.concatenate(directions), np.concatenate(areas)


def _sphere(shape: Sphere, element_size: float) -> SurfaceElements:
    directions, areas = _spherical_bands(shape.radius, math.pi, element_size)
    return SurfaceElements(np.asarray(shape.center, float) + shape.radius * directions, directions, areas)


def _ellipsoid(shape: Ellipsoid, element_size: float) -> SurfaceElements:
    radii = np.asarray(shape.radii, float)
    rotation = rotation_from_rpy(shape.rpy)
    affine = rotation @ np.diag(radii)
    normal_map = rotation @ np.diag(1.0 / radii)
    gauss_x, gauss_w = np.polynomial.legendre.leggauss(3)

    def point(theta: np.ndarray, phi: np.ndarray) -> np.ndarray:
        return np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], axis=-1)

    def jacobian(theta: np.ndarray, phi: np.ndarray) -> np.ndarray:
        d_theta = (
            np.stack([np.cos(theta) * np.cos(phi), np.cos(theta) * np.sin(phi), -np.sin(theta)], axis=-1) @ affine.T
        )
        d_phi = (
            np.stack([-np.sin(theta) * np.sin(phi), np.sin(theta) * np.cos(phi), np.zeros_like(theta)], axis=-1)
            @ affine.T
        )
        return np.linalg.norm(np.cross(d_theta, d_phi), axis=-1)

    meridian = np.linalg.norm(
        np.diff(point(np.linspace(0, math.pi, 257), np.zeros(257)) @ affine.T, axis=0), axis=1
    ).sum()
    meridian = max(
        meridian,
        np.linalg.norm(
            np.diff(point(np.linspace(0, math.pi, 257), np.full(257, 0.5 * math.pi)) @ affine.T, axis=0), axis=1
        ).sum(),
    )
    bands = _count(meridian, element_size, 2)
    edges = np.linspace(0.0, math.pi, bands + 1)
    centres, normals, areas = [], [], []
    ring = np.linspace(0.0, 2.0 * math.pi, 257)
    for k in range(bands):
        t0, t1 = edges[k], edges[k + 1]
        mid = 0.5 * (t0 + t1)
        circumference = np.linalg.norm(np.diff(point(np.full(257, mid), ring) @ affine.T, axis=0), axis=1).sum()
        count = _count(circumference, element_size, 3)
        p_edges = (np.arange(count + 1) + 0.5 * (k % 2)) * (2.0 * math.pi / count)
        p0, p1 = p_edges[:-1], p_edges[1:]
        area = np.zeros(count)
        for gi, wi in zip(gauss_x, gauss_w, strict=True):
            theta = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * gi
            for gj, wj in zip(gauss_x, gauss_w, strict=True):
                phi = 0.5 * (p0 + p1) + 0.5 * (p1 - p0) * gj
                area += 0.25 * (t1 - t0) * (p1 - p0) * wi * wj * jacobian(np.full(count, theta), phi)
        unit = point(np.full(count, mid), 0.5 * (p0 + p1))
        normal = unit @ normal_map.T
        centres.append(np.asarray(shape.center, float) + unit @ affine.T)
        normals.append(normal / np.linalg.norm(normal, axis=1, keepdims=True))
        areas.append(area)
    return SurfaceElements(np.concatenate(centres), np.concatenate(normals), np.concatenate(areas))


def _box(shape: Box, element_size: float) -> SurfaceElements:
    rotation = rotation_from_rpy(shape.rpy)
    half = 0.5 * np.asarray(shape.size, float)
    centres, normals, areas = [], [], []
    for axis in range(3):
        u, v = [i for i in range(3) if i != axis]
        nu, nv = _count(2 * half[u], element_size), _count(2 * half[v], element_size)
        gu = (np.arange(nu) + 0.5) / nu * 2 * half[u] - half[u]
        gv = (np.arange(nv) + 0.5) / nv * 2 * half[v] - half[v]
        grid_u, grid_v = (g.ravel() for g in np.meshgrid(gu, gv, indexing="ij"))
        for sign in (1.0, -1.0):
            local = np.zeros((nu * nv, 3))
            local[:, u], local[:, v], local[:, axis] = grid_u, grid_v, sign * half[axis]
            normal = np.zeros((nu * nv, 3))
            normal[:, axis] = sign
            centres.append(np.asarray(shape.center, float) + local @ rotation.T)
            normals.append(normal @ rotation.T)
            areas.append(np.full(nu * nv, 4 * half[u] * half[v] / (nu * nv)))
    return SurfaceElements(np.concatenate(centres), np.concatenate(normals), np.concatenate(areas))


def _tube(a: np.ndarray, b: np.ndarray, radius: float, element_size: float) -> SurfaceElements:
    """The curved side of the cylinder from a to b."""
    frame = _axis_frame(b - a)
    length = float(np.linalg.norm(b - a))
    n_axial, n_around = _count(length, element_size), _count(2 * math.pi * radius, element_size, 3)
    t = (np.arange(n_axial) + 0.5) / n_axial * length
    phi = (np.arange(n_around) + 0.5) / n_around * 2 * math.pi
    grid_t, grid_phi = (g.ravel() for g in np.meshgrid(t, phi, indexing="ij"))
    radial = np.column_stack([np.cos(grid_phi), np.sin(grid_phi), np.zeros_like(grid_phi)]) @ frame.T
    centres = a + np.outer(grid_t, frame[:, 2]) + radius * radial
    return SurfaceElements(centres, radial, np.full(len(grid_t), length * 2 * math.pi * radius / (n_axial * n_around)))


def _disk(centre: np.ndarray, normal: np.ndarray, radius: float, element_size: float) -> SurfaceElements:
    frame = _axis_frame(normal)
    rings = _count(radius, element_size)
    edges = np.linspace(0.0, radius, rings + 1)
    centres, areas = [], []
    for k in range(rings):
        r0, r1 = edges[k], edges[k + 1]
        mid = math.sqrt(0.5 * (r0 * r0 + r1 * r1))
        count = _count(2 * math.pi * mid, element_size, 3)
        phi = (np.arange(count) + 0.5) / count * 2 * math.pi
        centres.append(centre + mid * (np.column_stack([np.cos(phi), np.sin(phi), np.zeros(count)]) @ frame.T))
        areas.append(np.full(count, math.pi * (r1 * r1 - r0 * r0) / count))
    centres_all = np.concatenate(centres)
    return SurfaceElements(centres_all, np.tile(frame[:, 2], (len(centres_all), 1)), np.concatenate(areas))


def _cap(centre: np.ndarray, pole: np.ndarray, radius: float, element_size: float) -> SurfaceElements:
    directions, areas = _spherical_bands(radius, 0.5 * math.pi, element_size)
    directions = directions @ _axis_frame(pole).T
    return SurfaceElements(centre + radius * directions, directions, areas)


def _mesh(shape: Mesh, element_size: float) -> SurfaceElements:
    centres, normals, areas = [], [], []
    for v0, v1, v2 in shape.triangles():
        cross = np.cross(v1 - v0, v2 - v0)
        area = 0.5 * float(np.linalg.norm(cross))
        if area == 0.0:
            continue
        k = _count(max(np.linalg.norm(v1 - v0), np.linalg.norm(v2 - v1), np.linalg.norm(v0 - v2)), element_size)
        e1, e2 = (v1 - v0) / k, (v2 - v0) / k
        for i in range(k):
            for j in range(k - i):
                # Upward sub-triangle (i, j) and, where it fits, the inverted one beside it.
                centres.append(v0 + (i + 1 / 3) * e1 + (j + 1 / 3) * e2)
                if i + j < k - 1:
                    centres.append(v0 + (i + 2 / 3) * e1 + (j + 2 / 3) * e2)
        count = k * k
        normals += [cross / (2.0 * area)] * count
        areas += [area / count] * count
    return SurfaceElements(np.asarray(centres, float).reshape(-1, 3), np.asarray(normals, float).reshape(-1, 3), np.asarray(areas, float))


def sample_shape(shape: Shape, element_size: float) -> SurfaceElements:
    """Surface patches of one shape (body frame)."""
    if isinstance(shape, Mesh):
        return _mesh(shape, element_size)
    if isinstance(shape, Sphere):
        return _sphere(shape, element_size)
    if isinstance(shape, Ellipsoid):
        return _ellipsoid(shape, element_size)
    if isinstance(shape, Box):
        return _box(shape, element_size)
    if isinstance(shape, (Capsule, Cylinder)):
        a, b = np.asarray(shape.a, float), np.asarray(shape.b, float)
        axis = (b - a) / np.linalg.norm(b - a)
        parts = [_tube(a, b, shape.radius, element_size)]
        if isinstance(shape, Capsule):
            parts += [_cap(b, axis, shape.radius, element_size), _cap(a, -axis, shape.radius, element_size)]
        else:
            parts += [_disk(b, axis, shape.radius, element_size), _disk(a, -axis, shape.radius, element_size)]
        return SurfaceElements.concatenate(parts)
    raise TypeError(f"unknown shape {type(shape).__name__}")


def sample_body(shapes: list[Shape], element_size: float) -> SurfaceElements:
    """Patches of all shapes of one body, without those inside another of its shapes."""
    parts = []
    for i, shape in enumerate(shapes):
        elements = sample_shape(shape, element_size)
        outside = np.ones(len(elements), dtype=bool)
        for j, other in enumerate(shapes):
            if j != i:
                outside &= ~contains(other, elements.centres)
        parts.append(elements.select(outside))
    return SurfaceElements.concatenate(parts)


def surface_area(shape: Shape) -> float:
    """Exact surface area [m^2] (the ellipsoid's by fine quadrature), for checks."""
    if isinstance(shape, Sphere):
        return 4 * math.pi * shape.radius**2
    if isinstance(shape, Box):
        x, y, z = shape.size
        return 2 * (x * y + y * z + z * x)
    if isinstance(shape, Capsule):
        return 2 * math.pi * shape.radius * shape.length() + 4 * math.pi * shape.radius**2
    if isinstance(shape, Cylinder):
        return 2 * math.pi * shape.radius * shape.length() + 2 * math.pi * shape.radius**2
    if isinstance(shape, Ellipsoid):
        return float(_ellipsoid(shape, min(shape.radii) / 40).areas.sum())
    if isinstance(shape, Mesh):
        t = shape.triangles()
        return 0.5 * float(np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1).sum())
    raise TypeError(f"unknown shape {type(shape).__name__}")
