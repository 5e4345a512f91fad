"""A kinematics table (``KINEMATICS_SIZE`` per body, BodyIndex order) checked against the plant's own poses and velocities."""

import numpy as np
from pydrake.multibody.tree import BodyIndex

from hydrowalk.body_kinematics import KINEMATICS_SIZE


def assert_kinematics_are_drakes(plant, context, kinematics: np.ndarray, atol: float) -> None:
    """Every body's [R | p], w and v in ``kinematics`` equal ``EvalBodyPoseInWorld`` and
    ``EvalBodySpatialVelocityInWorld`` at ``context`` to ``atol``."""
    table = kinematics.reshape(-1, KINEMATICS_SIZE)
    assert table.shape[0] == plant.num_bodies()
    for index in range(plant.num_bodies()):
        body = plant.get_body(BodyIndex(index))
        X = plant.EvalBodyPoseInWorld(context, body)
        V = plant.EvalBodySpatialVelocityInWorld(context, body)
        np.testing.assert_allclose(table[index, 0:12].reshape(3, 4), X.GetAsMatrix34(), rtol=0, atol=atol, err_msg=body.name())
        np.testing.assert_allclose(table[index, 12:15], V.rotational(), rtol=0, atol=atol, err_msg=body.name())
        np.testing.assert_allclose(table[index, 15:18], V.translational(), rtol=0, atol=atol, err_msg=body.name())
