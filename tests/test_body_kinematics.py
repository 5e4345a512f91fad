"""``body_kinematics``: the plant's body poses and spatial velocities as one vector computed from its
state, equal to Drake's own to rounding, and read by the sensors and the liquid with the same results
as the plant's lists."""

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.multibody.tree import BodyIndex

from hydrowalk.body_kinematics import KINEMATICS_SIZE, BodyKinematicsSystem, gather_kinematics
from hydrowalk.control.sensors import CharacterSensors
from hydrowalk.environment import Environment
from hydrowalk.liquid.liquid_forces import LiquidForces
from hydrowalk.liquid.medium import Liquid
from hydrowalk.model.poses import set_start_state
from tests.blocks.harness import build_alone
from tests.drake_kinematics import assert_kinematics_are_drakes

LIST_PORTS = ("body_poses", "body_spatial_velocities")


def moving_plant(alone, seed: int = 0) -> None:
    """Standing 2 mm into the floor (feet in contact), the joints moving."""
    plant, pc = alone.plant, alone.plant_context
    rng = np.random.default_rng(seed)
    set_start_state(plant, pc, alone.model, "standing")
    q = plant.GetPositions(pc)
    q[6] -= 0.002
    plant.SetPositions(pc, q)
    v = np.zeros(plant.num_velocities())
    v[6:] = rng.normal(0, 0.3, v.size - 6)
    plant.SetVelocities(pc, v)


def kinematics_of(alone) -> np.ndarray:
    system = BodyKinematicsSystem(alone.plant)
    context = system.CreateDefaultContext()
    system.GetInputPort("state").FixValue(context, alone.plant.GetPositionsAndVelocities(alone.plant_context))
    return np.array(system.get_output_port().Eval(context), copy=True)


@pytest.fixture(scope="module")
def sensors():
    return build_alone(CharacterSensors())


def test_the_vector_is_drakes_body_poses_and_velocities(sensors):
    plant, pc = sensors.plant, sensors.plant_context
    moving_plant(sensors)
    table = kinematics_of(sensors).reshape(-1, KINEMATICS_SIZE)
    assert_kinematics_are_drakes(plant, pc, table, atol=1e-13)
    rows = [3, 1]
    gathered_poses, gathered_velocities = np.full((2, 3, 4), np.nan), np.full((2, 6), np.nan)
    gather_kinematics(table.ravel(), np.array(rows, dtype=np.int64), gathered_poses, gathered_velocities)
    for k, i in enumerate(rows):
        body = plant.get_body(BodyIndex(i))
        np.testing.assert_allclose(gathered_poses[k], plant.EvalBodyPoseInWorld(pc, body).GetAsMatrix34(), rtol=0, atol=1e-13)
        np.testing.assert_allclose(gathered_velocities[k], plant.EvalBodySpatialVelocityInWorld(pc, body).get_coeffs(), rtol=0, atol=1e-13)


def _with_lists_and_with_vector(alone, output: str, extra=()) -> tuple[np.ndarray, np.ndarray]:
    plant, pc = alone.plant, alone.plant_context
    lists, vector = alone.context(), alone.context()
    for name in (*LIST_PORTS, *extra):
        value = AbstractValue.Make(getattr(plant, f"get_{name}_output_port")().Eval(pc))
        alone.system.GetInputPort(name).FixValue(lists, value)
        if name not in LIST_PORTS:
            alone.system.GetInputPort(name).FixValue(vector, value)
    alone.system.GetInputPort("body_kinematics").FixValue(vector, kinematics_of(alone))
    return alone.eval(lists, output), alone.eval(vector, output)


def test_the_sensors_read_from_the_vector_are_the_sensors_read_from_the_lists(sensors):
    moving_plant(sensors, seed=1)
    from_lists, from_vector = _with_lists_and_with_vector(sensors, "sensors", extra=("contact_results",))
    assert np.any(from_lists[-10:] != 0.0)  # feet on the floor: contact forces in the vector
    # The vector is computed from the state, the lists by Drake: equal to rounding.
    np.testing.assert_allclose(from_vector, from_lists, rtol=1e-12, atol=1e-12)


def test_the_liquid_read_from_the_vector_is_the_liquid_read_from_the_lists():
    alone = build_alone(LiquidForces(element_size=0.04), env=Environment(name="test", liquid=Liquid(height=0.7)))
    moving_plant(alone, seed=2)
    for output in ("buoyancy_force", "drag_force", "drag_torque_about_parent", "buoyancy_center"):
        from_lists, from_vector = _with_lists_and_with_vector(alone, output)
        assert np.any(from_lists != 0.0), output
        np.testing.assert_allclose(from_vector, from_lists, rtol=1e-10, atol=1e-12, err_msg=output)
