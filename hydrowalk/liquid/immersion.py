"""Immersed volume and centre of buoyancy of a shape below a plane (paper section 4, F_B).

Every function returns the volume V of the part of a shape that lies on the
immersed side of the plane ``n . p <= d`` and its first moment ``M = integral of p dV``
(so the centre of buoyancy is ``M / V``), all in the body frame. ``n`` must be a unit
vector (the world's up direction seen from the body), ``d`` the height of the
plane above the body origin along ``n``.

Methods, by shape:

* sphere and ellipsoid: exact. The ellipsoid is the affine image ``c + C u`` of the
  unit ball, the plane maps to a plane, and the cut of the unit ball is a spherical cap.
* box: exact. Each face is clipped against the plane (Sutherland-Hodgman) and the
  clipped faces are coned to a point on the plane (divergence theorem): the cut face
  itself then contributes nothing, so its polygon never has to be built.
* cylinder: exact. Along the axis every section is a disk cut by a line whose offset
  varies linearly, so volume and moments are closed-form antiderivatives of the
  circular-segment area (with Simpson's rule on a nearly horizontal axis, where the
  closed form would divide by the small axial slope).
* capsule: the exact cylinder plus two hemispherical caps, each integrated by
  Gauss-Legendre quadrature in the latitude angle, split where a section becomes
  fully wet or dry (found in closed form), so the quadrature only sees smooth pieces.
* mesh (a closed triangle surface): exact, as the box. Each triangle is one packed
  row: clipped against the plane and coned to the point of the plane nearest the
  body origin, the same apex for every triangle of the body, so the rows' signed
  sums are the volume and moment of the mesh's immersed part.

Shapes are packed once into rows of a float array (``pack_shapes``) so the per-step
kernel runs without Python objects; the functions are compiled by numba when present.
"""

import math

import numpy as np

from hydrowalk.geometry import Box, Capsule, Cylinder, Ellipsoid, Mesh, Shape, Sphere, rotation_from_rpy
from hydrowalk.liquid._jit import njit

SHAPE_ELLIPSOID = 0
SHAPE_BOX = 1
SHAPE_CAPSULE = 2
SHAPE_CYLINDER = 3
SHAPE_TRIANGLE = 4
SHAPE_ROW = 20
"""Row layout of a packed shape: 0 kind, 1 body (position in the volumes list), 2 full volume,
3:6 full centroid; ellipsoid 6:15 C = R diag(radii) (row-major); box 6:15 R (row-major),
15:18 half sizes; capsule and cylinder 6:9 end a, 9:12 unit axis u, 12 length, 13 radius;
triangle of a mesh (one row per face) 2 signed volume of the cone from the body origin,
3:6 that cone's centroid, 6:15 corners v0, v1, v2."""

# Vertices of the box [-b, b]^3 are indexed i + 2 j + 4 k (i, j, k = 0 for -b, 1 for +b);
# each face lists its corners counter-clockwise seen from outside.
_BOX_FACES = np.array(
    [[1, 3, 7, 5], [0, 4, 6, 2], [2, 6, 7, 3], [0, 1, 5, 4], [4, 5, 7, 6], [0, 2, 3, 1]], dtype=np.int64
)


def _pack_mesh(shape: Mesh, body: int) -> np.ndarray:
    triangles = shape.triangles()
    rows = np.zeros((len(triangles), SHAPE_ROW))
    rows[:, 0] = SHAPE_TRIANGLE
    rows[:, 1] = body
    rows[:, 2] = np.einsum("ij,ij->i", triangles[:, 0], np.cross(triangles[:, 1], triangles[:, 2])) / 6.0
    rows[:, 3:6] = triangles.sum(axis=1) / 4.0
    rows[:, 6:15] = triangles.reshape(-1, 9)
    return rows


def pack_shapes(shapes: list[Shape], body: int) -> np.ndarray:
    """Rows (one per shape, one per triangle of a mesh) x SHAPE_ROW describing ``shapes`` of body number ``body``."""
    meshes = [_pack_mesh(shape, body) for shape in shapes if isinstance(shape, Mesh)]
    shapes = [shape for shape in shapes if not isinstance(shape, Mesh)]
    rows = np.zeros((len(shapes), SHAPE_ROW))
    for i, shape in enumerate(shapes):
        row = rows[i]
        row[1] = body
        row[2] = shape.volume()
        if isinstance(shape, (Sphere, Ellipsoid)):
            radii = [shape.radius] * 3 if isinstance(shape, Sphere) else list(shape.radii)
            rotation = np.eye(3) if isinstance(shape, Sphere) else rotation_from_rpy(shape.rpy)
            row[0] = SHAPE_ELLIPSOID
            row[3:6] = shape.center
            row[6:15] = (rotation @ np.diag(radii)).ravel()
            row[15] = float(np.prod(radii))
        elif isinstance(shape, Box):
            row[0] = SHAPE_BOX
            row[3:6] = shape.center
            row[6:15] = rotation_from_rpy(shape.rpy).ravel()
            row[15:18] = 0.5 * np.asarray(shape.size, float)
        elif isinstance(shape, (Capsule, Cylinder)):
            a, b = np.asarray(shape.a, float), np.asarray(shape.b, float)
            length = float(np.linalg.norm(b - a))
            row[0] = SHAPE_CAPSULE if isinstance(shape, Capsule) else SHAPE_CYLINDER
            row[3:6] = 0.5 * (a + b)
            row[6:9] = a
            row[9:12] = (b - a) / length if length > 0.0 else [0.0, 0.0, 1.0]
            row[12] = length
            row[13] = shape.radius
        else:
            raise TypeError(f"unknown shape {type(shape).__name__}")
    return np.concatenate([rows, *meshes]) if meshes else rows


@njit
def _disk_area_below(x: float) -> float:
    """Area of {y1 <= x} inside the unit disk."""
    if x >= 1.0:
        return math.pi
    if x <= -1.0:
        return 0.0
    return 0.5 * math.pi + math.asin(x) + x * math.sqrt(1.0 - x * x)


@njit
def _disk_moment_below(x: float) -> float:
    """First moment along y1 of {y1 <= x} inside the unit disk."""
    if x >= 1.0 or x <= -1.0:
        return 0.0
    q = 1.0 - x * x
    return -2.0 / 3.0 * q * math.sqrt(q)


@njit
def _area_antiderivative(e: float, br: float, r: float) -> float:
    """G(e) = integral from -inf to e of the wet section area S(e') de', for a disk of radius r
    whose wet part is {beta rho1 <= e'} (br = beta r)."""
    if e >= br:
        return math.pi * r * r * e
    if e <= -br:
        return 0.0
    x = e / br
    s = math.sqrt(1.0 - x * x)
    return r * r * br * (0.5 * math.pi * x + x * math.asin(x) + s - s * s * s / 3.0)


@njit
def _first_antiderivative(e: float, br: float, r: float) -> float:
    """H(e) = integral of e' S(e') de' from -inf to e."""
    if e >= br:
        return r * r * math.pi * (0.5 * e * e - 0.125 * br * br)
    if e <= -br:
        return 0.0
    x = e / br
    s = math.sqrt(1.0 - x * x)
    p1 = (
        0.25 * math.pi * (x * x - 1.0)
        + 3.0 * math.pi / 16.0
        + math.asin(x) * (4.0 * x * x - 1.0) / 8.0
        + x * s * (1.0 + 2.0 * x * x) / 8.0
    )
    return r * r * br * br * p1


@njit
def _moment_antiderivative(e: float, br: float, r: float) -> float:
    """Integral of the section's first moment along rho1 (r^3 mu(e'/br)) from -inf to e."""
    if e >= br:
        return -0.25 * math.pi * r * r * r * br
    if e <= -br:
        return 0.0
    x = e / br
    s = math.sqrt(1.0 - x * x)
    big_mu = -2.0 / 3.0 * ((x * (5.0 - 2.0 * x * x) * s + 3.0 * math.asin(x)) / 8.0 + 3.0 * math.pi / 16.0)
    return r * r * r * br * big_mu


@njit
def _section(e: float, br: float, r: float) -> tuple[float, float]:
    """Wet area and its first moment along rho1 of one disk section."""
    if e >= br:
        return math.pi * r * r, 0.0
    if e <= -br:
        return 0.0, 0.0
    x = e / br
    return r * r * _disk_area_below(x), r * r * r * _disk_moment_below(x)


@njit
def _perpendicular(
    n0: float, n1: float, n2: float, u0: float, u1: float, u2: float
) -> tuple[float, float, float, float, float]:
    """alpha = n.u and the unit direction of n's part perpendicular to u, with its length beta."""
    alpha = n0 * u0 + n1 * u1 + n2 * u2
    p0, p1, p2 = n0 - alpha * u0, n1 - alpha * u1, n2 - alpha * u2
    beta = math.sqrt(p0 * p0 + p1 * p1 + p2 * p2)
    if beta > 1e-15:
        return alpha, beta, p0 / beta, p1 / beta, p2 / beta
    return alpha, 0.0, 0.0, 0.0, 0.0


@njit
def cylinder_cut(
    a0: float,
    a1: float,
    a2: float,
    u0: float,
    u1: float,
    u2: float,
    length: float,
    r: float,
    n0: float,
    n1: float,
    n2: float,
    d: float,
) -> tuple[float, float, float, float]:
    """(V, Mx, My, Mz) of the cylinder from a along unit u over ``length`` (no end caps' curvature:
    flat ends) below the plane n.p <= d."""
    alpha, beta, q0, q1, q2 = _perpendicular(n0, n1, n2, u0, u1, u2)
    e_a = d - (n0 * a0 + n1 * a1 + n2 * a2)
    br = beta * r
    reach = 0.5 * abs(alpha) * length + br
    e_mid = e_a - 0.5 * alpha * length
    if e_mid <= -reach or length <= 0.0:
        return 0.0, 0.0, 0.0, 0.0
    if e_mid >= reach:
        volume = math.pi * r * r * length
        return (
            volume,
            volume * (a0 + 0.5 * length * u0),
            volume * (a1 + 0.5 * length * u1),
            volume * (a2 + 0.5 * length * u2),
        )
    e_b = e_a - alpha * length
    if abs(alpha) * length > 2e-3 * r:
        d_area = _area_antiderivative(e_a, br, r) - _area_antiderivative(e_b, br, r)
        volume = d_area / alpha
        axial = (e_a * d_area - (_first_antiderivative(e_a, br, r) - _first_antiderivative(e_b, br, r))) / (
            alpha * alpha
        )
        radial = (_moment_antiderivative(e_a, br, r) - _moment_antiderivative(e_b, br, r)) / alpha
    else:
        # Nearly horizontal axis: composite Simpson over 8 panels (the section varies by
        # less than 2e-3 r of offset along the whole length).
        panels = 8
        volume = 0.0
        axial = 0.0
        radial = 0.0
        for k in range(panels + 1):
            t = length * k / panels
            weight = 1.0 if k == 0 or k == panels else (4.0 if k % 2 == 1 else 2.0)
            area, moment = _section(e_a - alpha * t, br, r)
            volume += weight * area
            axial += weight * t * area
            radial += weight * moment
        scale = length / (3.0 * panels)
        volume *= scale
        axial *= scale
        radial *= scale
    return (
        volume,
        a0 * volume + u0 * axial + q0 * radial,
        a1 * volume + u1 * axial + q1 * radial,
        a2 * volume + u2 * axial + q2 * radial,
    )


@njit
def hemisphere_cut(
    p0: float,
    p1: float,
    p2: float,
    w0: float,
    w1: float,
    w2: float,
    r: float,
    n0: float,
    n1: float,
    n2: float,
    d: float,
    nodes: np.ndarray,
    weights: np.ndarray,
) -> tuple[float, float, float, float]:
    """(V, Mx, My, Mz) of the half ball {|x - P| <= r, (x - P).w >= 0} below n.x <= d.

    Sections perpendicular to w at tau = r sin(theta) are disks of radius r cos(theta);
    Gauss-Legendre (``nodes``, ``weights`` on [-1, 1]) integrates over theta on each piece
    between the angles where a section turns fully wet or fully dry.
    """
    e = d - (n0 * p0 + n1 * p1 + n2 * p2)
    if e <= -r:
        return 0.0, 0.0, 0.0, 0.0
    if e >= r:
        volume = 2.0 / 3.0 * math.pi * r * r * r
        axial = 0.25 * math.pi * r**4
        return volume, p0 * volume + w0 * axial, p1 * volume + w1 * axial, p2 * volume + w2 * axial
    alpha, beta, q0, q1, q2 = _perpendicular(n0, n1, n2, w0, w1, w2)
    psi = math.atan2(beta, alpha)
    base = math.asin(e / r)
    cuts = np.empty(14)
    cuts[0] = 0.0
    count = 1
    for start in (base - psi, math.pi - base - psi, base + psi, math.pi - base + psi):
        for turn in (-1.0, 0.0, 1.0):
            theta = start + 2.0 * math.pi * turn
            if 0.0 < theta < 0.5 * math.pi:
                cuts[count] = theta
                count += 1
    cuts[count] = 0.5 * math.pi
    count += 1
    cuts = np.sort(cuts[:count])
    volume = 0.0
    axial = 0.0
    radial = 0.0
    for piece in range(count - 1):
        lo, hi = cuts[piece], cuts[piece + 1]
        if hi - lo <= 0.0:
            continue
        mid = 0.5 * (lo + hi)
        depth = e - alpha * r * math.sin(mid)
        half_width = beta * r * math.cos(mid)
        if depth <= -half_width:
            continue
        if depth >= half_width:
            t_lo, t_hi = r * math.sin(lo), r * math.sin(hi)
            volume += math.pi * (r * r * (t_hi - t_lo) - (t_hi**3 - t_lo**3) / 3.0)
            axial += math.pi * (0.5 * r * r * (t_hi * t_hi - t_lo * t_lo) - 0.25 * (t_hi**4 - t_lo**4))
            continue
        half = 0.5 * (hi - lo)
        for k in range(nodes.shape[0]):
            theta = mid + half * nodes[k]
            tau = r * math.sin(theta)
            rho = r * math.cos(theta)
            x = (e - alpha * tau) / (beta * rho)
            jacobian = half * weights[k] * rho
            area = rho * rho * _disk_area_below(x)
            volume += jacobian * area
            axial += jacobian * tau * area
            radial += jacobian * rho * rho * rho * _disk_moment_below(x)
    return (
        volume,
        p0 * volume + w0 * axial + q0 * radial,
        p1 * volume + w1 * axial + q1 * radial,
        p2 * volume + w2 * axial + q2 * radial,
    )


@njit
def ellipsoid_cut(row: np.ndarray, n0: float, n1: float, n2: float, d: float) -> tuple[float, float, float, float]:
    """(V, Mx, My, Mz) of the ellipsoid c + C u (|u| <= 1) below n.p <= d: a unit-ball cap."""
    c0, c1, c2 = row[3], row[4], row[5]
    m0 = row[6] * n0 + row[9] * n1 + row[12] * n2
    m1 = row[7] * n0 + row[10] * n1 + row[13] * n2
    m2 = row[8] * n0 + row[11] * n1 + row[14] * n2
    reach = math.sqrt(m0 * m0 + m1 * m1 + m2 * m2)
    t = (d - (n0 * c0 + n1 * c1 + n2 * c2)) / reach
    det = row[15]
    if t <= -1.0:
        return 0.0, 0.0, 0.0, 0.0
    if t >= 1.0:
        volume = row[2]
        return volume, volume * c0, volume * c1, volume * c2
    h = 1.0 + t
    unit_volume = math.pi * h * h * (2.0 - t) / 3.0
    along = -0.25 * math.pi * (1.0 - t * t) ** 2 / reach
    u0, u1, u2 = along * m0, along * m1, along * m2
    volume = det * unit_volume
    return (
        volume,
        det * (c0 * unit_volume + row[6] * u0 + row[7] * u1 + row[8] * u2),
        det * (c1 * unit_volume + row[9] * u0 + row[10] * u1 + row[11] * u2),
        det * (c2 * unit_volume + row[12] * u0 + row[13] * u1 + row[14] * u2),
    )


@njit
def box_cut(row: np.ndarray, n0: float, n1: float, n2: float, d: float) -> tuple[float, float, float, float]:
    """(V, Mx, My, Mz) of the box below n.p <= d: exact clipped-polyhedron volume and moment."""
    c0, c1, c2 = row[3], row[4], row[5]
    # Plane in box coordinates x = R^T (p - c): w.x <= e.
    w0 = row[6] * n0 + row[9] * n1 + row[12] * n2
    w1 = row[7] * n0 + row[10] * n1 + row[13] * n2
    w2 = row[8] * n0 + row[11] * n1 + row[14] * n2
    e = d - (n0 * c0 + n1 * c1 + n2 * c2)
    b0, b1, b2 = row[15], row[16], row[17]
    reach = abs(w0) * b0 + abs(w1) * b1 + abs(w2) * b2
    if e <= -reach:
        return 0.0, 0.0, 0.0, 0.0
    if e >= reach:
        volume = row[2]
        return volume, volume * c0, volume * c1, volume * c2
    corners = np.empty((8, 3))
    for index in range(8):
        corners[index, 0] = b0 if index & 1 else -b0
        corners[index, 1] = b1 if index & 2 else -b1
        corners[index, 2] = b2 if index & 4 else -b2
    # Apex of the cones: a point on the cutting plane (|w| = 1).
    a0, a1, a2 = e * w0, e * w1, e * w2
    polygon = np.empty((8, 3))
    volume = 0.0
    m0 = 0.0
    m1 = 0.0
    m2 = 0.0
    for face in range(6):
        count = 0
        for k in range(4):
            i = _BOX_FACES[face, k]
            j = _BOX_FACES[face, (k + 1) % 4]
            di = e - (w0 * corners[i, 0] + w1 * corners[i, 1] + w2 * corners[i, 2])
            dj = e - (w0 * corners[j, 0] + w1 * corners[j, 1] + w2 * corners[j, 2])
            if di >= 0.0:
                polygon[count, 0] = corners[i, 0]
                polygon[count, 1] = corners[i, 1]
                polygon[count, 2] = corners[i, 2]
                count += 1
            if (di > 0.0 and dj < 0.0) or (di < 0.0 and dj > 0.0):
                s = di / (di - dj)
                polygon[count, 0] = corners[i, 0] + s * (corners[j, 0] - corners[i, 0])
                polygon[count, 1] = corners[i, 1] + s * (corners[j, 1] - corners[i, 1])
                polygon[count, 2] = corners[i, 2] + s * (corners[j, 2] - corners[i, 2])
                count += 1
        for k in range(1, count - 1):
            x0, y0, z0 = polygon[0, 0] - a0, polygon[0, 1] - a1, polygon[0, 2] - a2
            x1, y1, z1 = polygon[k, 0] - a0, polygon[k, 1] - a1, polygon[k, 2] - a2
            x2, y2, z2 = polygon[k + 1, 0] - a0, polygon[k + 1, 1] - a1, polygon[k + 1, 2] - a2
            tet = (x0 * (y1 * z2 - z1 * y2) - y0 * (x1 * z2 - z1 * x2) + z0 * (x1 * y2 - y1 * x2)) / 6.0
            volume += tet
            m0 += tet * (x0 + x1 + x2)
            m1 += tet * (y0 + y1 + y2)
            m2 += tet * (z0 + z1 + z2)
    # Tet centroid = apex + (sum of the three offsets) / 4; back to body coordinates.
    l0 = a0 * volume + 0.25 * m0
    l1 = a1 * volume + 0.25 * m1
    l2 = a2 * volume + 0.25 * m2
    return (
        volume,
        c0 * volume + row[6] * l0 + row[7] * l1 + row[8] * l2,
        c1 * volume + row[9] * l0 + row[10] * l1 + row[11] * l2,
        c2 * volume + row[12] * l0 + row[13] * l1 + row[14] * l2,
    )


@njit
def capsule_cut(
    row: np.ndarray, n0: float, n1: float, n2: float, d: float, nodes: np.ndarray, weights: np.ndarray
) -> tuple[float, float, float, float]:
    """(V, Mx, My, Mz) of the capsule below n.p <= d: exact cylinder plus two quadrature caps."""
    a0, a1, a2 = row[6], row[7], row[8]
    u0, u1, u2 = row[9], row[10], row[11]
    length, r = row[12], row[13]
    alpha = n0 * u0 + n1 * u1 + n2 * u2
    e_mid = d - (n0 * row[3] + n1 * row[4] + n2 * row[5])
    reach = 0.5 * abs(alpha) * length + r
    if e_mid <= -reach:
        return 0.0, 0.0, 0.0, 0.0
    if e_mid >= reach:
        volume = row[2]
        return volume, volume * row[3], volume * row[4], volume * row[5]
    v, x, y, z = cylinder_cut(a0, a1, a2, u0, u1, u2, length, r, n0, n1, n2, d)
    b0, b1, b2 = a0 + length * u0, a1 + length * u1, a2 + length * u2
    vb, xb, yb, zb = hemisphere_cut(b0, b1, b2, u0, u1, u2, r, n0, n1, n2, d, nodes, weights)
    va, xa, ya, za = hemisphere_cut(a0, a1, a2, -u0, -u1, -u2, r, n0, n1, n2, d, nodes, weights)
    return v + vb + va, x + xb + xa, y + yb + ya, z + zb + za


@njit
def triangle_cut(row: np.ndarray, n0: float, n1: float, n2: float, d: float) -> tuple[float, float, float, float]:
    """Signed (V, Mx, My, Mz) of one mesh triangle's part below n.p <= d, coned to the apex d n."""
    a0, a1, a2 = d * n0, d * n1, d * n2
    polygon = np.empty((4, 3))
    count = 0
    for k in range(3):
        i, j = 6 + 3 * k, 6 + 3 * ((k + 1) % 3)
        di = d - (n0 * row[i] + n1 * row[i + 1] + n2 * row[i + 2])
        dj = d - (n0 * row[j] + n1 * row[j + 1] + n2 * row[j + 2])
        if di >= 0.0:
            polygon[count, 0], polygon[count, 1], polygon[count, 2] = row[i] - a0, row[i + 1] - a1, row[i + 2] - a2
            count += 1
        if (di > 0.0 and dj < 0.0) or (di < 0.0 and dj > 0.0):
            s = di / (di - dj)
            polygon[count, 0] = row[i] + s * (row[j] - row[i]) - a0
            polygon[count, 1] = row[i + 1] + s * (row[j + 1] - row[i + 1]) - a1
            polygon[count, 2] = row[i + 2] + s * (row[j + 2] - row[i + 2]) - a2
            count += 1
    volume = m0 = m1 = m2 = 0.0
    for k in range(1, count - 1):
        x0, y0, z0 = polygon[0, 0], polygon[0, 1], polygon[0, 2]
        x1, y1, z1 = polygon[k, 0], polygon[k, 1], polygon[k, 2]
        x2, y2, z2 = polygon[k + 1, 0], polygon[k + 1, 1], polygon[k + 1, 2]
        tet = (x0 * (y1 * z2 - z1 * y2) - y0 * (x1 * z2 - z1 * x2) + z0 * (x1 * y2 - y1 * x2)) / 6.0
        volume += tet
        m0 += tet * (x0 + x1 + x2)
        m1 += tet * (y0 + y1 + y2)
        m2 += tet * (z0 + z1 + z2)
    return volume, a0 * volume + 0.25 * m0, a1 * volume + 0.25 * m1, a2 * volume + 0.25 * m2


@njit
def shape_cut(
    row: np.ndarray, n0: float, n1: float, n2: float, d: float, nodes: np.ndarray, weights: np.ndarray
) -> tuple[float, float, float, float]:
    """(V, Mx, My, Mz) of one packed shape below the plane n.p <= d (body frame, |n| = 1)."""
    kind = int(row[0])
    if kind == SHAPE_ELLIPSOID:
        return ellipsoid_cut(row, n0, n1, n2, d)
    if kind == SHAPE_BOX:
        return box_cut(row, n0, n1, n2, d)
    if kind == SHAPE_CAPSULE:
        return capsule_cut(row, n0, n1, n2, d, nodes, weights)
    if kind == SHAPE_TRIANGLE:
        return triangle_cut(row, n0, n1, n2, d)
    return cylinder_cut(row[6], row[7], row[8], row[9], row[10], row[11], row[12], row[13], n0, n1, n2, d)


def quadrature_rule(order: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights on [-1, 1]."""
    nodes, weights = np.polynomial.legendre.leggauss(order)
    return np.ascontiguousarray(nodes), np.ascontiguousarray(weights)


def immersed_part(
    shape: Shape, normal: np.ndarray, offset: float, quadrature_order: int = 8
) -> tuple[float, np.ndarray]:
    """Volume [m^3] and centre of buoyancy (body frame) [m] of ``shape`` below n.p <= offset.

    A convenience for tests and tools; the per-step kernel calls ``shape_cut`` directly.
    """
    n = np.asarray(normal, float)
    n = n / np.linalg.norm(n)
    nodes, weights = quadrature_rule(quadrature_order)
    volume = mx = my = mz = 0.0
    for row in pack_shapes([shape], 0):
        v, x, y, z = shape_cut(row, float(n[0]), float(n[1]), float(n[2]), float(offset), nodes, weights)
        volume, mx, my, mz = volume + v, mx + x, my + y, mz + z
    centre = np.array([mx, my, mz]) / volume if volume > 0.0 else np.full(3, np.nan)
    return volume, centre
