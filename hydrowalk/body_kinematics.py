"""``body_kinematics``: the plant's body poses and spatial velocities as one vector.

The plant's ``body_poses`` and ``body_spatial_velocities`` outputs are lists of Drake objects,
and in Python every read converts each element again (a pybind object and a numpy array per
body and port). ``BodyKinematicsSystem`` converts them once per plant state into one vector
that every block reads with a single ``Eval``. Layout: for every body of the plant, in
``BodyIndex`` order (the world body first), ``KINEMATICS_SIZE`` numbers, world frame:

==========  ==  =====================================================
0:12        12  X_WB as its 3 x 4 matrix [R_WB | p_WBo], row-major [m]
12:15       3   w_WB, angular velocity [rad/s]
15:18       3   v_WBo, velocity of the body origin [m/s]
==========  ==  =====================================================

The numbers are copies of the plant's own, bit for bit.
"""

from collections.abc import Sequence

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialVelocity
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk._jit import njit

KINEMATICS_SIZE = 18
"""Entries per body of the ``body_kinematics`` vector."""


class BodyKinematicsSystem(LeafSystem):
    """Flattens a plant's body poses and spatial velocities into one vector.

    .. pydrake_system::

        name: BodyKinematics
        input_ports:
        - body_poses
        - body_spatial_velocities
        output_ports:
        - body_kinematics
    """

    def __init__(self, plant: MultibodyPlant) -> None:
        super().__init__()
        self.num_bodies = plant.num_bodies()
        self._poses = self.DeclareAbstractInputPort("body_poses", AbstractValue.Make([RigidTransform()]))
        self._velocities = self.DeclareAbstractInputPort("body_spatial_velocities", AbstractValue.Make([SpatialVelocity()]))
        self.DeclareVectorOutputPort(
            "body_kinematics",
            KINEMATICS_SIZE * self.num_bodies,
            self._calc,
            prerequisites_of_calc={self._poses.ticket(), self._velocities.ticket()},
        )

    def _calc(self, context: Context, output: BasicVector) -> None:
        out = output.get_mutable_value().reshape(self.num_bodies, KINEMATICS_SIZE)
        poses, velocities = kinematics_from_lists(self._poses.Eval(context), self._velocities.Eval(context))
        out[:, 0:12] = poses.reshape(-1, 12)
        out[:, 12:18] = velocities


def kinematics_from_lists(poses: list, velocities: list, rows: Sequence[int] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Poses (n x 3 x 4, [R | p]) and spatial velocities (n x 6, [w | v]) of the bodies ``rows``
    (BodyIndex values; None: all) from the plant's ``body_poses`` and ``body_spatial_velocities``
    lists: one pybind call per body and port."""
    if rows is not None:
        poses, velocities = [poses[i] for i in rows], [velocities[i] for i in rows]
    return np.array(list(map(RigidTransform.GetAsMatrix34, poses))), np.array(list(map(SpatialVelocity.get_coeffs, velocities)))


def split_kinematics(kinematics: np.ndarray, rows: np.ndarray | list[int]) -> tuple[np.ndarray, np.ndarray]:
    """Poses (n x 3 x 4, [R | p]) and spatial velocities (n x 6, [w | v]) of the bodies ``rows``
    (BodyIndex values) from a ``body_kinematics`` vector, both C-contiguous copies."""
    table = kinematics.reshape(-1, KINEMATICS_SIZE)[rows]
    return np.ascontiguousarray(table[:, 0:12]).reshape(-1, 3, 4), np.ascontiguousarray(table[:, 12:18])


@njit
def gather_kinematics(kinematics: np.ndarray, rows: np.ndarray, poses: np.ndarray, velocities: np.ndarray) -> None:
    """``poses`` (n x 3 x 4, [R | p]) and ``velocities`` (n x 6, [w | v]) of the bodies ``rows``
    (BodyIndex values, int64) copied from a ``body_kinematics`` vector into the given arrays:
    ``split_kinematics`` without allocating."""
    for i in range(rows.shape[0]):
        o = KINEMATICS_SIZE * rows[i]
        for a in range(3):
            for b in range(4):
                poses[i, a, b] = kinematics[o + 4 * a + b]
        for a in range(6):
            velocities[i, a] = kinematics[o + 12 + a]
