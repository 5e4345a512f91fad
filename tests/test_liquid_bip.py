"""The Bip's volume model as the liquid sees it: total volume, densities, overlaps, buoyancy at depth."""

import itertools

import numpy as np
import pytest
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant

from hydrowalk.geometry import bounding_radius, contains
from hydrowalk.liquid.liquid_forces import LiquidForces, LiquidForcesSystem
from hydrowalk.liquid.medium import Liquid
from hydrowalk.model.character import CharacterSpec, load_character
from hydrowalk.model.plant import add_character


@pytest.fixture(scope="module")
def spec() -> CharacterSpec:
    return load_character()


def test_total_volume(spec: CharacterSpec) -> None:
    total = sum(spec.body_volume(b.name) for b in spec.bodies)
    assert total == pytest.approx(0.068, abs=0.002)


def test_every_body_is_about_as_dense_as_water(spec: CharacterSpec) -> None:
    for body in spec.bodies:
        density = body.mass / spec.body_volume(body.name)
        assert 950.0 <= density <= 1100.0, f"{body.name}: {density:.0f} kg/m^3"


def test_shapes_of_different_bodies_barely_overlap_in_the_zero_pose(spec: CharacterSpec) -> None:
    positions = spec.zero_pose_body_positions()
    rng = np.random.default_rng(0)

    def box_of(body) -> tuple[np.ndarray, np.ndarray]:
        spheres = [bounding_radius(s) for s in body.volume]
        return np.min([positions[body.name] + c - r for c, r in spheres], axis=0), np.max(
            [positions[body.name] + c + r for c, r in spheres], axis=0
        )

    def inside(body, points: np.ndarray) -> np.ndarray:
        mask = np.zeros(len(points), dtype=bool)
        for shape in body.volume:
            mask |= contains(shape, points - positions[body.name])
        return mask

    total = sum(spec.body_volume(b.name) for b in spec.bodies)
    overlaps = {}
    for a, b in itertools.combinations(spec.bodies, 2):
        (lo_a, hi_a), (lo_b, hi_b) = box_of(a), box_of(b)
        lo, hi = np.maximum(lo_a, lo_b), np.minimum(hi_a, hi_b)
        if np.any(hi <= lo):
            continue
        points = lo + rng.random((200_000, 3)) * (hi - lo)
        shared = (inside(a, points) & inside(b, points)).mean() * np.prod(hi - lo)
        if shared > 0:
            overlaps[f"{a.name}/{b.name}"] = shared
    assert sum(overlaps.values()) < 0.02 * total, {k: f"{v / total:.2%}" for k, v in overlaps.items()}


def test_standing_bip_buoyancy_grows_with_depth(spec: CharacterSpec) -> None:
    """Buoyancy of the standing Bip (zero pose, soles on the floor) against the shapes'
    volume below each height, computed independently by Monte Carlo in the world."""
    plant = MultibodyPlant(1e-3)
    model = add_character(plant, spec)
    plant.Finalize()
    context = plant.CreateDefaultContext()
    positions = spec.zero_pose_body_positions()
    sole = (
        min(positions[b.name][2] + c[2] - r for b in spec.bodies for s in b.contact for c, r in [bounding_radius(s)])
        if any(b.contact for b in spec.bodies)
        else 0.0
    )
    plant.SetFreeBodyPose(context, model.root, RigidTransform([0, 0, -sole]))
    rng = np.random.default_rng(1)
    for height in (0.25, 0.5, 1.0):
        system = LiquidForcesSystem(
            plant,
            {model.bodies[b.name]: b.volume for b in spec.bodies},
            Liquid(height=height),
            LiquidForces(element_size=0.04),
        )
        liquid_context = system.CreateDefaultContext()
        system.get_input_port(0).FixValue(liquid_context, plant.get_body_poses_output_port().Eval(context))
        system.get_input_port(1).FixValue(liquid_context, plant.get_body_spatial_velocities_output_port().Eval(context))
        volume = system.GetOutputPort("immersed_volume").Eval(liquid_context).sum()
        # Below 1 m everything of the standing Bip lies within |x| < 0.25 m, |y| < 0.3 m.
        extent = np.array([0.5, 0.6, height])
        points = rng.random((1_000_000, 3)) * extent - [0.25, 0.3, 0.0]
        inside = np.zeros(len(points), dtype=bool)
        for body in spec.bodies:
            for shape in body.volume:
                inside |= contains(shape, points - positions[body.name] - [0, 0, -sole])
        reference = inside.mean() * np.prod(extent)
        assert volume == pytest.approx(reference, rel=0.03), height
