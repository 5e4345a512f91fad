"""Small plants for checking the liquid block: free bodies made of volume shapes.

Used by the tests and the benchmark; handy for trying the block on anything else.
"""

import dataclasses

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialVelocity
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import RigidBody, SpatialInertia
from pydrake.systems.framework import Context, Diagram, DiagramBuilder

from hydrowalk.geometry import Shape
from hydrowalk.liquid.liquid_forces import LiquidForces, LiquidForcesSystem
from hydrowalk.liquid.medium import Liquid


@dataclasses.dataclass
class FreeBodyRig:
    """A diagram of a plant of free bodies wired to a LiquidForcesSystem."""

    diagram: Diagram
    plant: MultibodyPlant
    liquid: LiquidForcesSystem
    bodies: list[RigidBody]
    context: Context

    @property
    def plant_context(self) -> Context:
        return self.plant.GetMyContextFromRoot(self.context)

    @property
    def liquid_context(self) -> Context:
        return self.liquid.GetMyContextFromRoot(self.context)

    def set_state(self, body: int, pose: RigidTransform, velocity: np.ndarray | None = None) -> None:
        """Pose X_WB and spatial velocity [omega, v] (world) of body number ``body``."""
        self.plant.SetFreeBodyPose(self.plant_context, self.bodies[body], pose)
        spatial = SpatialVelocity(np.zeros(6) if velocity is None else np.asarray(velocity, float))
        self.plant.SetFreeBodySpatialVelocity(self.plant_context, self.bodies[body], spatial)

    def output(self, name: str) -> np.ndarray:
        return np.asarray(self.liquid.GetOutputPort(name).Eval(self.liquid_context))


def free_body_rig(
    shapes_per_body: list[list[Shape]],
    liquid: Liquid,
    config: LiquidForces | None = None,
    densities: list[float] | None = None,
    time_step: float = 1e-3,
    connect_forces: bool = True,
) -> FreeBodyRig:
    """Free bodies of uniform density (default 1000 kg/m^3) with the given volume shapes.

    Inertia is that of a solid sphere of the same volume (adequate for checks); gravity
    is Drake's default. With ``connect_forces`` the liquid's forces drive the plant.
    """
    builder = DiagramBuilder()
    plant = builder.AddSystem(MultibodyPlant(time_step))
    bodies = []
    for i, shapes in enumerate(shapes_per_body):
        volume = sum(s.volume() for s in shapes)
        density = 1000.0 if densities is None else densities[i]
        radius = max(1e-3, (3 * volume / (4 * np.pi)) ** (1 / 3))
        inertia = SpatialInertia.SolidSphereWithDensity(density, radius)
        bodies.append(plant.AddRigidBody(f"body_{i}", inertia))
    plant.Finalize()
    system = builder.AddSystem(
        LiquidForcesSystem(plant, dict(zip(bodies, shapes_per_body, strict=True)), liquid, config)
    )
    builder.Connect(plant.get_body_poses_output_port(), system.GetInputPort("body_poses"))
    builder.Connect(plant.get_body_spatial_velocities_output_port(), system.GetInputPort("body_spatial_velocities"))
    if connect_forces:
        builder.Connect(system.GetOutputPort("applied_spatial_force"), plant.get_applied_spatial_force_input_port())
    diagram = builder.Build()
    return FreeBodyRig(diagram, plant, system, bodies, diagram.CreateDefaultContext())
