"""``!CharacterSensors``: read the plant once per controller tick into one flat vector.

Every walking block takes this ``sensors`` vector instead of reading the plant
itself, so the plant's outputs are converted to numpy once per tick, however many
blocks there are. Layout (bodies in character-file order, n = 15 for the Bip), see
``SensorLayout``:

====================  ======  ==================================================
rotations             9 n     R_WB of each body, row-major
positions             3 n     COM (= body frame origin) of each body, world [m]
angular_velocities    3 n     w_WB, world [rad/s]
linear_velocities     3 n     v_WB of the COM, world [m/s]
com                   3       whole-body centre of mass, world [m]
com_velocity          3       whole-body COM velocity, world [m/s]
foot_force            2       vertical ground force on foot + toes, left, right [N]
heel_toe_force        4       vertical force on the rear / front half of each sole
                              (left rear, left front, right rear, right front) [N]
foot_cop              4       centre of pressure of foot + toes in the foot frame, x and y,
                              left then right (0 where the foot carries no load) [m]
====================  ======  ==================================================
"""

import dataclasses
import operator

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialVelocity
from pydrake.multibody.plant import ContactResults
from pydrake.multibody.tree import BodyIndex
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk._jit import njit
from hydrowalk.body_kinematics import KINEMATICS_SIZE, gather_kinematics, kinematics_from_lists
from hydrowalk.build_context import BuildContext
from hydrowalk.control.skeleton import Skeleton
from hydrowalk.ports import ConnectedInputs
from hydrowalk.registry import REGISTRY


class SensorLayout:
    """Slices of the ``sensors`` vector for a character with ``n`` bodies."""

    def __init__(self, n: int) -> None:
        self.n = n
        o = 0
        self.rotations = slice(o, o + 9 * n)
        o += 9 * n
        self.positions = slice(o, o + 3 * n)
        o += 3 * n
        self.angular_velocities = slice(o, o + 3 * n)
        o += 3 * n
        self.linear_velocities = slice(o, o + 3 * n)
        o += 3 * n
        self.com = slice(o, o + 3)
        o += 3
        self.com_velocity = slice(o, o + 3)
        o += 3
        self.foot_force = slice(o, o + 2)
        o += 2
        self.heel_toe_force = slice(o, o + 4)
        o += 4
        self.foot_cop = slice(o, o + 4)
        o += 4
        self.size = o

    def unpack(self, x: np.ndarray) -> "SensorView":
        n = self.n
        return SensorView(
            x[self.rotations].reshape(n, 3, 3),
            x[self.positions].reshape(n, 3),
            x[self.angular_velocities].reshape(n, 3),
            x[self.linear_velocities].reshape(n, 3),
            x[self.com],
            x[self.com_velocity],
            x[self.foot_force],
            x[self.heel_toe_force],
            x[self.foot_cop],
        )

    def pack(self, view: "SensorView") -> np.ndarray:
        x = np.zeros(self.size)
        x[self.rotations] = np.asarray(view.R).ravel()
        x[self.positions] = np.asarray(view.p).ravel()
        x[self.angular_velocities] = np.asarray(view.w).ravel()
        x[self.linear_velocities] = np.asarray(view.v).ravel()
        x[self.com] = view.com
        x[self.com_velocity] = view.com_velocity
        x[self.foot_force] = view.foot_force
        x[self.heel_toe_force] = view.heel_toe_force
        x[self.foot_cop] = view.foot_cop
        return x


@dataclasses.dataclass(slots=True)
class SensorView:
    R: np.ndarray
    p: np.ndarray
    w: np.ndarray
    v: np.ndarray
    com: np.ndarray
    com_velocity: np.ndarray
    foot_force: np.ndarray
    heel_toe_force: np.ndarray
    foot_cop: np.ndarray


@dataclasses.dataclass
class CharacterSensors:
    """Body poses, velocities, COM and foot forces in one vector (read once per tick)."""

    heel_toe_split: float = -0.015
    """Contact points behind this x in the foot frame count as heel [m] (the foot COM is at 0). Default -0.015."""


class CharacterSensorsSystem(ConnectedInputs, LeafSystem):
    """Flattens the plant's body poses, velocities and foot contact forces.

    .. pydrake_system::

        name: CharacterSensors
        input_ports:
        - body_poses
        - body_spatial_velocities
        - contact_results
        - body_kinematics (optional)
        output_ports:
        - sensors

    Where ``body_kinematics`` (``hydrowalk.body_kinematics``: the plant's poses and velocities
    as one vector) is connected, it is read instead of ``body_poses`` and ``body_spatial_velocities``.
    """

    def __init__(self, plant, model, config: CharacterSensors, skeleton: Skeleton | None = None) -> None:
        LeafSystem.__init__(self)
        self.skeleton = skeleton or Skeleton(plant, model)
        self.layout = SensorLayout(self.skeleton.n_bodies)
        self._plant = plant
        self._idx = [int(i) for i in self.skeleton.plant_body_index]
        self._masses = self.skeleton.masses / self.skeleton.total_mass
        self._split = config.heel_toe_split
        # Per foot/toe plant body: 2 side (0 left, 1 right) + 1 if toes (the code foot_contact_sums reads).
        self._code: dict[int, int] = {}
        for name, code in (("l_foot", 0), ("l_toes", 1), ("r_foot", 2), ("r_toes", 3)):
            if name in model.bodies:
                self._code[int(model.bodies[name].index())] = code
        self._feet = np.array([self.skeleton.b("l_foot"), self.skeleton.b("r_foot")], dtype=np.int64)
        self._poses = self.DeclareAbstractInputPort("body_poses", AbstractValue.Make([RigidTransform()]))
        self._vels = self.DeclareAbstractInputPort("body_spatial_velocities", AbstractValue.Make([SpatialVelocity()]))
        self._contacts = self.DeclareAbstractInputPort("contact_results", AbstractValue.Make(ContactResults()))
        self._kinematics = self.DeclareVectorInputPort("body_kinematics", KINEMATICS_SIZE * plant.num_bodies())
        self._rows = np.array(self._idx, dtype=np.int64)
        self._no_kinematics, self._no_rows = np.zeros(0), np.zeros(0, dtype=np.int64)
        # Each evaluation's poses and velocities, read from ``body_kinematics`` (pack_sensors keeps no reference).
        self._pose_buffer = np.zeros((len(self._idx), 3, 4))
        self._velocity_buffer = np.zeros((len(self._idx), 6))
        # Each evaluation's foot contacts (``_calc``, ``reserve_contacts``) and foot values.
        self.reserve_contacts(16)
        self._forces = np.zeros(10)
        self.optional_inputs = frozenset({"body_kinematics"})
        """Inputs the diagram builder may leave unconnected."""
        self.DeclareVectorOutputPort(
            "sensors",
            self.layout.size,
            self._calc,
            prerequisites_of_calc={self._poses.ticket(), self._vels.ticket(), self._contacts.ticket(), self._kinematics.ticket()},
        )

    def _calc(self, context: Context, output: BasicVector) -> None:
        # Per contact on a foot or toe body: its code, the sign of the force on it, fz and the point (world).
        contacts: ContactResults = self._contacts.Eval(context)
        count = contacts.num_point_pair_contacts()
        if count > self._codes.shape[0]:
            self.reserve_contacts(count)
        m = 0
        code_of, pair = self._code.get, contacts.point_pair_contact_info
        codes, signs, fz, points = self._codes, self._signs, self._fz, self._points
        for c in range(count):
            info = pair(c)
            code, sign = code_of(operator.index(info.bodyB_index())), 1.0  # the force is on B, world
            if code is None:
                code, sign = code_of(operator.index(info.bodyA_index())), -1.0
                if code is None:
                    continue
            codes[m] = code
            signs[m] = sign
            fz[m] = info.contact_force()[2]
            points[m] = info.contact_point()
            m += 1
        if self.has_input(self._kinematics, context):
            kinematics, rows, M, C = self._kinematics.Eval(context), self._rows, self._pose_buffer, self._velocity_buffer
        else:
            kinematics, rows = self._no_kinematics, self._no_rows
            M, C = kinematics_from_lists(self._poses.Eval(context), self._vels.Eval(context), self._idx)
        sensors_kernel(
            kinematics, rows, M, C, self._feet, self._codes, self._signs, self._fz, self._points, m, self._split, self._masses,
            self._forces, output.get_mutable_value(),
        )  # fmt: skip

    def reserve_contacts(self, count: int) -> None:
        """Room for ``count`` foot contacts in the buffers each evaluation fills (grown as needed)."""
        self._codes = np.zeros(count, dtype=np.int64)
        self._signs = np.zeros(count)
        self._fz = np.zeros(count)
        self._points = np.zeros((count, 3))


@njit
def sensors_kernel(
    kinematics: np.ndarray,
    rows: np.ndarray,
    M: np.ndarray,
    C: np.ndarray,
    feet: np.ndarray,
    codes: np.ndarray,
    signs: np.ndarray,
    fz: np.ndarray,
    points: np.ndarray,
    m: int,
    split: float,
    masses: np.ndarray,
    forces: np.ndarray,
    out: np.ndarray,
) -> None:
    """``out`` = the sensors vector of the poses M and velocities C (``pack_sensors``) with the foot
    values of the first m contacts (``foot_contact_sums``, ``foot_contact_means``; ``forces`` the 10 of
    them). M and C are first gathered from the bodies ``rows`` of the ``body_kinematics`` vector
    ``kinematics``; with no ``rows`` they are used as given."""
    gather_kinematics(kinematics, rows, M, C)
    forces[:] = 0.0
    foot_contact_sums(M, feet, codes[:m], signs[:m], fz[:m], points[:m], split, forces)
    foot_contact_means(forces)
    pack_sensors(M, C, masses, forces, out)


@njit
def foot_contact_sums(
    M: np.ndarray,
    feet: np.ndarray,
    codes: np.ndarray,
    signs: np.ndarray,
    fz: np.ndarray,
    points: np.ndarray,
    split: float,
    forces: np.ndarray,
) -> None:
    """Add to ``forces`` (10: foot_force, heel_toe_force, then per side the sums of fz x and fz y in the
    foot frame) the contacts k with code 2 side + toe (``codes``), force sign signs[k] * fz[k] on the foot
    and point ``points[k]`` (world), for foot bodies ``feet`` (rows of M, n x 3 x 4 = [R | p])."""
    for k in range(codes.shape[0]):
        side, toe = codes[k] // 2, codes[k] % 2
        f = signs[k] * fz[k]
        forces[side] += f
        F = M[feet[side]]
        d0, d1, d2 = points[k, 0] - F[0, 3], points[k, 1] - F[1, 3], points[k, 2] - F[2, 3]
        local_x = F[0, 0] * d0 + F[1, 0] * d1 + F[2, 0] * d2
        local_y = F[0, 1] * d0 + F[1, 1] * d1 + F[2, 1] * d2
        if toe == 1:
            forces[2 + 2 * side + 1] += f
        else:
            forces[2 + 2 * side + (0 if local_x < split else 1)] += f
        forces[6 + 2 * side] += f * local_x
        forces[7 + 2 * side] += f * local_y


@njit
def foot_contact_means(forces: np.ndarray) -> None:
    """Turn the moment sums of ``forces`` (``foot_contact_sums``) into centres of pressure (0 where unloaded)."""
    for side in range(2):
        load = forces[side]
        for a in range(2):
            forces[6 + 2 * side + a] = forces[6 + 2 * side + a] / load if load > 1e-9 else 0.0


@njit
def pack_sensors(M: np.ndarray, C: np.ndarray, masses: np.ndarray, forces: np.ndarray, out: np.ndarray) -> None:
    """``out`` = the sensors vector (``SensorLayout``) from body poses M (n, 3, 4) = [R | p], spatial
    velocities C (n, 6) = [w | v], mass fractions and the 10 foot values (forces, centres of pressure)."""
    n = M.shape[0]
    o_p, o_w, o_v = 9 * n, 12 * n, 15 * n
    o_com = 18 * n
    for i in range(n):
        for a in range(3):
            for b in range(3):
                out[9 * i + 3 * a + b] = M[i, a, b]
            out[o_p + 3 * i + a] = M[i, a, 3]
            out[o_w + 3 * i + a] = C[i, a]
            out[o_v + 3 * i + a] = C[i, 3 + a]
    for a in range(3):
        com = 0.0
        com_v = 0.0
        for i in range(n):
            com += masses[i] * M[i, a, 3]
            com_v += masses[i] * C[i, 3 + a]
        out[o_com + a] = com
        out[o_com + 3 + a] = com_v
    for k in range(forces.shape[0]):
        out[o_com + 6 + k] = forces[k]


def make_character_sensors(config: CharacterSensors, ctx: BuildContext) -> CharacterSensorsSystem:
    return CharacterSensorsSystem(ctx.plant, ctx.model, config, skeleton=ctx.skeleton)


REGISTRY.add(CharacterSensors, make_character_sensors)


def sensors_from_plant(
    plant, plant_context, skeleton: Skeleton, foot_force=(0.0, 0.0), heel_toe_force=(0.0, 0.0, 0.0, 0.0), foot_cop=(0.0, 0.0, 0.0, 0.0)
) -> np.ndarray:
    """A ``sensors`` vector computed from a plant context (for tests and tools), with given foot forces and centres of pressure."""
    layout = SensorLayout(skeleton.n_bodies)
    bodies = [plant.get_body(BodyIndex(int(i))) for i in skeleton.plant_body_index]
    poses = [plant.EvalBodyPoseInWorld(plant_context, b) for b in bodies]
    vels = [plant.EvalBodySpatialVelocityInWorld(plant_context, b) for b in bodies]
    p = np.array([X.translation() for X in poses])
    v = np.array([V.translational() for V in vels])
    m = skeleton.masses / skeleton.total_mass
    view = SensorView(
        R=np.array([X.rotation().matrix() for X in poses]),
        p=p,
        w=np.array([V.rotational() for V in vels]),
        v=v,
        com=m @ p,
        com_velocity=m @ v,
        foot_force=np.asarray(foot_force, float),
        heel_toe_force=np.asarray(heel_toe_force, float),
        foot_cop=np.asarray(foot_cop, float),
    )
    return layout.pack(view)
