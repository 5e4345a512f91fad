"""``body_kinematics``: the plant's body poses and spatial velocities as one vector.

``BodyKinematicsSystem`` computes them from the plant's ``state`` output [q; v] with one numba
forward pass over the plant's tree (``hydrowalk.model.tree``), once per plant state, into one
vector that every block reads with a single ``Eval`` (the plant's own ``body_poses`` and
``body_spatial_velocities`` are lists of Drake objects that Python converts element by
element). Layout: for every body of the plant, in ``BodyIndex`` order (the world body first),
``KINEMATICS_SIZE`` numbers, world frame:

==========  ==  =====================================================
0:12        12  X_WB as its 3 x 4 matrix [R_WB | p_WBo], row-major [m]
12:15       3   w_WB, angular velocity [rad/s]
15:18       3   v_WBo, velocity of the body origin [m/s]
==========  ==  =====================================================

The numbers equal the plant's to rounding (tests/test_plant_tree.py).
"""

from collections.abc import Sequence

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialVelocity
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk._jit import njit
from hydrowalk.model.tree import KINEMATICS_SIZE, PlantTree

__all__ = ["KINEMATICS_SIZE", "BodyKinematicsSystem", "gather_kinematics", "kinematics_from_lists"]


class BodyKinematicsSystem(LeafSystem):
    """Every body's pose and spatial velocity, as one vector, from the plant's state.

    .. pydrake_system::

        name: BodyKinematics
        input_ports:
        - state
        output_ports:
        - body_kinematics
    """

    def __init__(self, plant: MultibodyPlant, tree: PlantTree | None = None) -> None:
        super().__init__()
        self.tree = tree or PlantTree(plant)
        self.num_bodies = plant.num_bodies()
        self._state = self.DeclareVectorInputPort("state", plant.num_positions() + plant.num_velocities())
        self.DeclareVectorOutputPort(
            "body_kinematics", KINEMATICS_SIZE * self.num_bodies, self._calc, prerequisites_of_calc={self._state.ticket()}
        )

    def _calc(self, context: Context, output: BasicVector) -> None:
        self.tree.kinematics(self._state.Eval(context), output.get_mutable_value())


def kinematics_from_lists(poses: list, velocities: list, rows: Sequence[int] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Poses (n x 3 x 4, [R | p]) and spatial velocities (n x 6, [w | v]) of the bodies ``rows``
    (BodyIndex values; None: all) from the plant's ``body_poses`` and ``body_spatial_velocities``
    lists: one pybind call per body and port."""
    if rows is not None:
        poses, velocities = [poses[i] for i in rows], [velocities[i] for i in rows]
    return np.array(list(map(RigidTransform.GetAsMatrix34, poses))), np.array(list(map(SpatialVelocity.get_coeffs, velocities)))


@njit
def gather_kinematics(kinematics: np.ndarray, rows: np.ndarray, poses: np.ndarray, velocities: np.ndarray) -> None:
    """``poses`` (n x 3 x 4, [R | p]) and ``velocities`` (n x 6, [w | v]) of the bodies ``rows``
    (BodyIndex values, int64) copied from a ``body_kinematics`` vector into the given arrays."""
    for i in range(rows.shape[0]):
        o = KINEMATICS_SIZE * rows[i]
        for a in range(3):
            for b in range(4):
                poses[i, a, b] = kinematics[o + 4 * a + b]
        for a in range(6):
            velocities[i, a] = kinematics[o + 12 + a]
