"""Immersed volume and centre of buoyancy of each shape against independent references."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hydrowalk.geometry import Box, Capsule, Cylinder, Ellipsoid, Shape, Sphere, bounding_radius, contains
from hydrowalk.liquid.immersion import immersed_part, pack_shapes, quadrature_rule, shape_cut

TILTED_SHAPES = [
    Capsule([0.01, 0.0, 0.12], [0.03, 0.02, -0.2], 0.069),
    Box([0.01, -0.02, 0.03], [0.16, 0.088, 0.068], [0.3, 0.5, -0.4]),
    Ellipsoid([-0.01, 0.0, 0.045], [0.12, 0.175, 0.14], [0.2, -0.6, 0.3]),
    Cylinder([0.0, 0.02, 0.1], [0.08, -0.03, -0.12], 0.05),
    Sphere([0.02, -0.01, 0.03], 0.1),
]


def inside_points(shape: Shape, per_axis: int = 120, seed: int = 0) -> tuple[np.ndarray, float]:
    """Points of a jittered grid (per_axis^3 cells over the bounding cube) inside ``shape``, and the cell volume."""
    rng = np.random.default_rng(seed)
    centre, radius = bounding_radius(shape)
    h = 2 * radius / per_axis
    axis = (np.arange(per_axis) + 0.5) * h - radius
    gx, gy = (g.ravel() for g in np.meshgrid(axis, axis, indexing="ij"))
    kept = []
    for z in axis:
        points = np.column_stack([gx, gy, np.full(gx.size, z)]) + centre + (rng.random((gx.size, 3)) - 0.5) * h
        kept.append(points[contains(shape, points)])
    return np.concatenate(kept), h**3


def random_unit(rng: np.random.Generator) -> np.ndarray:
    n = rng.normal(size=3)
    return n / np.linalg.norm(n)


@pytest.mark.parametrize("shape", TILTED_SHAPES, ids=lambda s: type(s).__name__)
def test_tilted_cut_matches_numeric_integration(shape: Shape) -> None:
    rng = np.random.default_rng(7)
    points, cell = inside_points(shape)
    _, radius = bounding_radius(shape)
    for wet_fraction in (0.15, 0.5, 0.85):
        n = random_unit(rng)
        heights = points @ n
        offset = float(np.quantile(heights, wet_fraction))
        wet = heights <= offset
        ref_volume, ref_cob = wet.sum() * cell, points[wet].mean(axis=0)
        volume, cob = immersed_part(shape, n, offset)
        assert volume == pytest.approx(ref_volume, rel=5e-3)
        assert np.linalg.norm(cob - ref_cob) <= 5e-3 * radius


@pytest.mark.parametrize(
    "shape",
    [Sphere([0.0, 0.0, 0.0], 0.1), Box([0.0, 0.0, 0.0], [0.1, 0.2, 0.3]), Capsule([0, 0, 0], [0, 0, 0.3], 0.05)],
)
def test_fully_immersed_and_dry(shape: Shape) -> None:
    n = np.array([0.3, -0.2, 0.9])
    volume, cob = immersed_part(shape, n, 10.0)
    assert volume == pytest.approx(shape.volume(), rel=1e-12)
    assert np.allclose(cob, bounding_radius(shape)[0], atol=1e-12)
    assert immersed_part(shape, n, -10.0)[0] == 0.0


def test_half_sphere_gives_half_and_hemisphere_centroid() -> None:
    sphere = Sphere([0.1, 0.2, 0.3], 0.2)
    n = np.array([1.0, 2.0, -2.0]) / 3.0
    volume, cob = immersed_part(sphere, n, float(n @ np.array(sphere.center)))
    assert volume == pytest.approx(0.5 * sphere.volume(), rel=1e-12)
    assert np.allclose(cob, np.array(sphere.center) - 3 / 8 * sphere.radius * n, atol=1e-12)


def test_sphere_cap_formula() -> None:
    r, h = 0.3, 0.1
    volume, cob = immersed_part(Sphere([0, 0, 0], r), np.array([0, 0, 1.0]), -r + h)
    assert volume == pytest.approx(math.pi * h * h * (3 * r - h) / 3, rel=1e-12)
    # Centroid of a cap of height h measured from the sphere centre: 3 (2r - h)^2 / (4 (3r - h)).
    assert cob[2] == pytest.approx(-3 * (2 * r - h) ** 2 / (4 * (3 * r - h)), rel=1e-12)


def test_axis_aligned_box_is_exact() -> None:
    box = Box([0.0, 0.0, 0.0], [0.2, 0.3, 0.4])
    for height in (-0.2, -0.13, 0.0, 0.05, 0.2):
        volume, cob = immersed_part(box, np.array([0.0, 0.0, 1.0]), height)
        assert volume == pytest.approx(0.2 * 0.3 * (height + 0.2), rel=1e-12, abs=1e-15)
        if volume > 0:
            assert cob == pytest.approx([0.0, 0.0, 0.5 * (height - 0.2)], abs=1e-12)


def test_upright_and_horizontal_cylinders_are_exact() -> None:
    r, length = 0.05, 0.4
    upright = Cylinder([0, 0, 0], [0, 0, length], r)
    volume, cob = immersed_part(upright, np.array([0, 0, 1.0]), 0.1)
    assert volume == pytest.approx(math.pi * r * r * 0.1, rel=1e-12)
    assert cob[2] == pytest.approx(0.05, rel=1e-12)
    lying = Cylinder([0, 0, 0], [length, 0, 0], r)
    for depth in (-0.03, 0.0, 0.02):
        volume, _ = immersed_part(lying, np.array([0, 0, 1.0]), depth)
        x = depth / r
        segment = r * r * (math.acos(-x) + x * math.sqrt(1 - x * x))
        assert volume == pytest.approx(segment * length, rel=1e-9)


def test_upright_capsule_is_cylinder_plus_caps() -> None:
    r, length = 0.05, 0.3
    capsule = Capsule([0, 0, 0], [0, 0, length], r)
    # Surface across the cylinder: the lower hemisphere plus part of the cylinder.
    volume, _ = immersed_part(capsule, np.array([0, 0, 1.0]), 0.1)
    assert volume == pytest.approx(2 / 3 * math.pi * r**3 + math.pi * r * r * 0.1, rel=1e-9)
    # Surface through the upper cap, 2 cm below the top: everything but a cap of height 0.02.
    volume, _ = immersed_part(capsule, np.array([0, 0, 1.0]), length + r - 0.02)
    top_cap = math.pi * 0.02**2 * (3 * r - 0.02) / 3
    assert volume == pytest.approx(capsule.volume() - top_cap, rel=1e-9)


@settings(max_examples=60, deadline=None)
@given(
    kind=st.integers(0, 4),
    nx=st.floats(-1, 1),
    ny=st.floats(-1, 1),
    nz=st.floats(-1, 1),
    depth=st.floats(-1.2, 1.2),
)
def test_wet_and_dry_parts_add_up(kind: int, nx: float, ny: float, nz: float, depth: float) -> None:
    """The part below a plane and the part above it make the whole shape, for any tilt."""
    n = np.array([nx, ny, nz])
    if np.linalg.norm(n) < 1e-3:
        n = np.array([0.0, 0.0, 1.0])
    n /= np.linalg.norm(n)
    shape = TILTED_SHAPES[kind]
    centre, radius = bounding_radius(shape)
    offset = float(n @ centre + depth * radius)
    nodes, weights = quadrature_rule(8)
    row = pack_shapes([shape], 0)[0]
    below = np.array(shape_cut(row, n[0], n[1], n[2], offset, nodes, weights))
    above = np.array(shape_cut(row, -n[0], -n[1], -n[2], -offset, nodes, weights))
    full = shape.volume()
    assert below[0] >= -1e-12 * full and above[0] >= -1e-12 * full
    assert below[0] + above[0] == pytest.approx(full, rel=2e-6)
    assert below[1:] + above[1:] == pytest.approx(full * centre, abs=2e-6 * full * radius)
