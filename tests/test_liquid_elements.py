"""Drag surface elements: areas, normals, closure, projected areas, internal patches dropped."""

import math

import numpy as np
import pytest

from hydrowalk.geometry import Box, Capsule, Cylinder, Ellipsoid, Sphere, contains
from hydrowalk.liquid.surface_elements import sample_body, sample_shape, surface_area

SHAPES = [
    Sphere([0.01, 0.02, 0.03], 0.1),
    Box([0.0, 0.01, 0.0], [0.16, 0.088, 0.068], [0.2, 0.1, -0.3]),
    Capsule([0.0, 0.0, 0.12], [0.005, 0.0, -0.2], 0.069),
    Cylinder([0.0, 0.0, 0.1], [0.03, 0.02, -0.1], 0.05),
    Ellipsoid([0.0, 0.0, 0.0], [0.12, 0.175, 0.14], [0.1, 0.2, 0.3]),
]


def spheroid_area(a: float, c: float) -> float:
    """Exact area of the spheroid with equatorial radius a and polar radius c < a (oblate)."""
    e = math.sqrt(1 - c * c / (a * a))
    return 2 * math.pi * a * a * (1 + (1 - e * e) / e * math.atanh(e))


@pytest.mark.parametrize("shape", SHAPES[:4], ids=lambda s: type(s).__name__)
def test_areas_sum_to_the_exact_surface_area(shape) -> None:
    for size in (0.04, 0.02, 0.01):
        assert sample_shape(shape, size).areas.sum() == pytest.approx(surface_area(shape), rel=1e-12)


def test_ellipsoid_area_matches_closed_form() -> None:
    oblate = Ellipsoid([0, 0, 0], [0.15, 0.15, 0.08], [0.4, 0.0, 0.7])
    assert sample_shape(oblate, 0.02).areas.sum() == pytest.approx(spheroid_area(0.15, 0.08), rel=1e-4)
    ball = Ellipsoid([0, 0, 0], [0.1, 0.1, 0.1])
    assert sample_shape(ball, 0.02).areas.sum() == pytest.approx(4 * math.pi * 0.01, rel=1e-4)


@pytest.mark.parametrize("shape", SHAPES, ids=lambda s: type(s).__name__)
def test_elements_sit_on_the_surface_and_point_outward(shape) -> None:
    elements = sample_shape(shape, 0.02)
    assert np.allclose(np.linalg.norm(elements.normals, axis=1), 1.0)
    eps = 1e-5
    assert contains(shape, elements.centres - eps * elements.normals).all()
    assert not contains(shape, elements.centres + eps * elements.normals).any()
    # Element size: none much bigger than asked for.
    assert elements.areas.max() <= 1.5 * 0.02**2


@pytest.mark.parametrize("shape", SHAPES, ids=lambda s: type(s).__name__)
def test_closed_surface_has_zero_vector_area_and_full_projected_area(shape) -> None:
    elements = sample_shape(shape, 0.01)
    scale = elements.areas.sum()
    assert np.linalg.norm((elements.areas[:, None] * elements.normals).sum(axis=0)) < 1e-3 * scale
    if isinstance(shape, Sphere):
        rng = np.random.default_rng(3)
        for _ in range(5):
            direction = rng.normal(size=3)
            direction /= np.linalg.norm(direction)
            projected = (elements.areas * np.maximum(0.0, elements.normals @ direction)).sum()
            assert projected == pytest.approx(math.pi * shape.radius**2, rel=5e-3)


def test_box_face_projected_area_is_exact() -> None:
    box = Box([0, 0, 0], [0.3, 0.2, 0.1])
    elements = sample_shape(box, 0.02)
    projected = (elements.areas * np.maximum(0.0, elements.normals @ np.array([1.0, 0.0, 0.0]))).sum()
    assert projected == pytest.approx(0.2 * 0.1, rel=1e-12)


def test_patches_inside_another_shape_of_the_body_are_dropped() -> None:
    big = Sphere([0, 0, 0], 0.1)
    small = Sphere([0.1, 0, 0], 0.05)
    elements = sample_body([big, small], 0.01)
    inside_big = np.linalg.norm(elements.centres, axis=1) < 0.1 - 1e-9
    inside_small = np.linalg.norm(elements.centres - [0.1, 0, 0], axis=1) < 0.05 - 1e-9
    assert not inside_big.any() and not inside_small.any()
    alone = sample_shape(big, 0.01).areas.sum() + sample_shape(small, 0.01).areas.sum()
    # The spheres meet in the plane x = x0; each loses the cap that lies inside the other.
    x0 = (0.1**2 + 0.1**2 - 0.05**2) / (2 * 0.1)
    buried = 2 * math.pi * 0.1 * (0.1 - x0) + 2 * math.pi * 0.05 * (0.05 - (0.1 - x0))
    assert elements.areas.sum() == pytest.approx(alone - buried, rel=0.01)
