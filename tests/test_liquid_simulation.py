"""Full Drake simulations with the liquid block driving the plant: floating and sinking."""

import math

import numpy as np
import pytest
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator

from hydrowalk.geometry import Box, Sphere
from hydrowalk.liquid.liquid_forces import LiquidForces
from hydrowalk.liquid.medium import Liquid
from hydrowalk.liquid.rigs import free_body_rig

G = 9.81


def test_block_of_density_500_floats_at_the_archimedes_draft() -> None:
    size = [0.4, 0.4, 0.2]
    rho_block, rho_liquid, height = 500.0, 1000.0, 1.0
    rig = free_body_rig(
        [[Box([0, 0, 0], size)]],
        Liquid(height=height, density=rho_liquid, viscosity=5.0),
        LiquidForces(element_size=0.04),
        [rho_block],
    )
    mass = rig.plant.CalcTotalMass(rig.plant_context)
    assert mass == pytest.approx(rho_block * np.prod(size))
    # Released 3 cm above its equilibrium; the drag damps the heave.
    draft = rho_block / rho_liquid * size[2]
    rest_z = height - draft + 0.5 * size[2]
    rig.set_state(0, RigidTransform([0, 0, rest_z + 0.03]))
    simulator = Simulator(rig.diagram, rig.context)
    heights = []
    for t in np.arange(0.0, 4.0, 0.01):
        simulator.AdvanceTo(t)
        heights.append(rig.plant.EvalBodyPoseInWorld(rig.plant_context, rig.bodies[0]).translation()[2])
    heights = np.array(heights)
    late = heights[len(heights) // 2 :]
    simulated_draft = height - (late.mean() - 0.5 * size[2])
    assert simulated_draft == pytest.approx(draft, rel=0.02)
    # Quadratic drag damps the heave slowly (amplitude ~ 1/t): well below the release's 6 cm swing.
    assert np.ptp(late) < 0.5 * np.ptp(heights[:100])


def test_sphere_sinks_at_the_drag_law_terminal_velocity() -> None:
    r, rho_sphere, rho_liquid, mu = 0.1, 2000.0, 1000.0, 3.0
    rig = free_body_rig(
        [[Sphere([0, 0, 0], r)]],
        Liquid(height=30.0, density=rho_liquid, viscosity=mu),
        LiquidForces(element_size=0.02),
        [rho_sphere],
    )
    volume = 4 / 3 * math.pi * r**3
    # Terminal when weight - buoyancy = 1/2 rho v^2 (pi r^2) Cd mu.
    expected = math.sqrt(2 * (rho_sphere - rho_liquid) * volume * G / (rho_liquid * math.pi * r * r * 1.0 * mu))
    rig.set_state(0, RigidTransform([0, 0, 20.0]))
    simulator = Simulator(rig.diagram, rig.context)
    simulator.AdvanceTo(3.0)
    velocity = rig.plant.EvalBodySpatialVelocityInWorld(rig.plant_context, rig.bodies[0]).translational()
    assert -velocity[2] == pytest.approx(expected, rel=0.03)
    assert abs(velocity[0]) + abs(velocity[1]) < 1e-3 * expected
