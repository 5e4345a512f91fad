"""``PlantTree``'s kernels against the plant: body poses and spatial velocities from the state vector
equal ``EvalBodyPoseInWorld`` / ``EvalBodySpatialVelocityInWorld``, and the generalized force of
spatial forces gives the accelerations Drake gives the same forces applied as
``ExternallyAppliedSpatialForce``, with the power of the forces equal to tau . v."""

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce, MultibodyPlant
from pydrake.multibody.tree import (
    BodyIndex,
    FixedOffsetFrame,
    PlanarJoint,
    PrismaticJoint,
    RevoluteJoint,
    SpatialInertia,
    UniversalJoint,
    WeldJoint,
)

from hydrowalk.control.sensors import CharacterSensors
from hydrowalk.errors import ConfigError
from hydrowalk.model.tree import KINEMATICS_SIZE, PlantTree
from tests.blocks.harness import build_alone
from tests.drake_kinematics import assert_kinematics_are_drakes


def bip_plant():
    alone = build_alone(CharacterSensors())
    return alone.plant, alone.plant_context


def chain_plant():
    """Welded, prismatic, universal and revolute joints with offset, rotated joint frames, and a free body."""
    plant = MultibodyPlant(0.0)
    inertia = SpatialInertia.SolidBoxWithMass(1.0, 0.1, 0.2, 0.3)
    bodies = [plant.AddRigidBody(f"b{i}", inertia) for i in range(5)]
    X = [RigidTransform(RollPitchYaw(0.3 * i, -0.2, 0.1 * i + 0.4), [0.1 * i, -0.05, 0.2]) for i in range(10)]

    def frames(parent, child, k):
        a = plant.AddFrame(FixedOffsetFrame(f"F{k}", parent.body_frame(), X[2 * k]))
        b = plant.AddFrame(FixedOffsetFrame(f"M{k}", child.body_frame(), X[2 * k + 1]))
        return a, b

    a, b = frames(plant.world_body(), bodies[0], 0)
    plant.AddJoint(WeldJoint("weld", a, b, RigidTransform([0.0, 0.1, 1.0])))
    a, b = frames(bodies[0], bodies[1], 1)
    plant.AddJoint(PrismaticJoint("slide", a, b, [0.0, 0.6, 0.8]))
    a, b = frames(bodies[1], bodies[2], 2)
    plant.AddJoint(UniversalJoint("cross", a, b))
    a, b = frames(bodies[2], bodies[3], 3)
    plant.AddJoint(RevoluteJoint("hinge", a, b, [0.48, 0.6, 0.64]))
    plant.Finalize()  # bodies[4] floats
    return plant, plant.CreateDefaultContext()


PLANTS = {"bip": bip_plant, "chain": chain_plant}


def random_state(plant, context, rng) -> np.ndarray:
    q = rng.normal(0.0, 0.8, plant.num_positions())
    plant.SetPositions(context, q)
    for index in range(plant.num_bodies()):
        body = plant.get_body(BodyIndex(index))
        if body.is_floating():
            quaternion = rng.normal(size=4)
            body_q = plant.GetPositions(context)
            start = body.floating_positions_start()
            body_q[start : start + 4] = quaternion / np.linalg.norm(quaternion)
            plant.SetPositions(context, body_q)
    plant.SetVelocities(context, rng.normal(0.0, 1.5, plant.num_velocities()))
    return plant.GetPositionsAndVelocities(context)


@pytest.fixture(scope="module", params=sorted(PLANTS))
def plant_and_context(request):
    return PLANTS[request.param]()


def test_poses_and_velocities_are_drakes_at_random_states(plant_and_context):
    plant, context = plant_and_context
    tree = PlantTree(plant)
    rng = np.random.default_rng(1)
    for _ in range(5):
        assert_kinematics_are_drakes(plant, context, tree.kinematics(random_state(plant, context, rng)), atol=1e-12)


def test_generalized_force_gives_drakes_accelerations_and_power(plant_and_context):
    plant, context = plant_and_context
    tree = PlantTree(plant)
    rng = np.random.default_rng(2)
    for _ in range(3):
        state = random_state(plant, context, rng)
        forces = rng.normal(0.0, 20.0, (plant.num_bodies(), 6))
        forces[0] = 0.0  # the world body feels nothing
        spatial = []
        for index in range(1, plant.num_bodies()):
            force = ExternallyAppliedSpatialForce()
            force.body_index = BodyIndex(index)
            force.p_BoBq_B = np.zeros(3)
            force.F_Bq_W = SpatialForce(forces[index])
            spatial.append(force)
        kinematics = tree.kinematics(state)
        tau = tree.generalized_force(kinematics, forces.copy())
        # Power: sum of F . V_body equals tau . v.
        velocities = kinematics.reshape(-1, KINEMATICS_SIZE)[:, 12:18]
        v = plant.GetVelocities(context)
        assert np.isclose(float(np.sum(forces * velocities)), float(tau @ v), rtol=1e-12, atol=1e-9)
        # The same accelerations from either input.
        plant.get_applied_spatial_force_input_port().FixValue(context, spatial)
        plant.get_applied_generalized_force_input_port().FixValue(context, np.zeros(plant.num_velocities()))
        from_spatial = plant.get_generalized_acceleration_output_port().Eval(context).copy()
        plant.get_applied_spatial_force_input_port().FixValue(context, [])
        plant.get_applied_generalized_force_input_port().FixValue(context, tau)
        from_generalized = plant.get_generalized_acceleration_output_port().Eval(context).copy()
        scale = max(1.0, float(np.max(np.abs(from_spatial))))
        np.testing.assert_allclose(from_generalized, from_spatial, rtol=0, atol=1e-10 * scale)


def test_an_unsupported_joint_is_refused():
    plant = MultibodyPlant(0.0)
    body = plant.AddRigidBody("b", SpatialInertia.SolidBoxWithMass(1.0, 0.1, 0.1, 0.1))
    plant.AddJoint(PlanarJoint("planar", plant.world_frame(), body.body_frame(), [0.0, 0.0, 0.0]))
    plant.Finalize()
    with pytest.raises(ConfigError, match="planar"):
        PlantTree(plant)
