"""The frames Drake's SDFormat parser builds from a character file, computed without parsing.

A pose in an SDFormat file is six decimal numbers (x y z roll pitch yaw). libsdformat
turns roll-pitch-yaw into a unit quaternion, resolves every pose through its pose
graph (each frame's pose relative to the model frame, then ``X_AB = X_MA⁻¹ X_MB``) in
gz-math's double arithmetic, and Drake turns the resulting quaternion into a rotation
matrix. Those steps round: a joint frame meant as an exact permutation comes out
with 2.2e-16 where the character file means 0, a joint position 0.175 as
0.17499999999999993.

``character_poses`` replays exactly these operations, in the same order, on the
numbers ``character_sdf`` writes (``pose_numbers``), so ``add_character`` builds the
parsed plant's frames, joint axes and geometry poses bit for bit
(tests/test_sdformat.py compares both plants number by number, on the Bip and on
characters with random joint frames). The replay follows libsdformat 16 / gz-math 9
as bundled with Drake 1.51; a Drake release that changes their arithmetic makes
that test fail.
"""

import dataclasses
import math

import numpy as np
from pydrake.common.eigen_geometry import Quaternion
from pydrake.geometry import Box as DrakeBox
from pydrake.geometry import Capsule as DrakeCapsule
from pydrake.geometry import Cylinder as DrakeCylinder
from pydrake.geometry import Ellipsoid as DrakeEllipsoid
from pydrake.geometry import Sphere as DrakeSphere
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from hydrowalk.geometry import Box, Capsule, Cylinder, Ellipsoid, Shape, Sphere
from hydrowalk.model.character import CharacterSpec, JointSpec

_Q = tuple[float, float, float, float]
"""A gz-math quaternion (w, x, y, z)."""
_V = tuple[float, float, float]
_IDENTITY: _Q = (1.0, 0.0, 0.0, 0.0)
UNIVERSAL_AXES = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
"""``<axis>`` and ``<axis2>`` of a universal joint: the joint frame's x and y."""


def written(values) -> list[float]:
    """The doubles a file carries for ``values``: each written as its shortest round-trip text, -0 as 0."""
    return [0.0 if v == 0.0 else v for v in (float(x) for x in np.asarray(values, float).ravel())]


def pose_numbers(X: RigidTransform) -> list[float]:
    """The six numbers of ``<pose>`` for ``X``: position, then Drake's roll-pitch-yaw of its rotation."""
    return written([*X.translation(), *RollPitchYaw(X.rotation()).vector()])


def frame_rotation(spec: JointSpec) -> RotationMatrix:
    """Joint frame orientation in the parent body frame as the character file means it."""
    if spec.type == "revolute":
        return RotationMatrix()
    x, y = (spec.axes if spec.type == "universal" else spec.frame_axes)[:2]
    x, y = np.asarray(x, float), np.asarray(y, float)
    return RotationMatrix(np.column_stack([x, y, np.cross(x, y)]))


def shape_pose(shape: Shape) -> tuple[RigidTransform, object]:
    """Drake geometry and its pose in the body frame for one of our primitives, as the character file means it.

    A capsule or cylinder's z axis runs from ``a`` to ``b``.
    """
    if isinstance(shape, Sphere):
        return RigidTransform(np.asarray(shape.center, float)), DrakeSphere(shape.radius)
    if isinstance(shape, (Capsule, Cylinder)):
        a, b = np.asarray(shape.a, float), np.asarray(shape.b, float)
        axis = b - a
        length = float(np.linalg.norm(axis))
        z = axis / length
        helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        x = np.cross(helper, z)
        x /= np.linalg.norm(x)
        R = RotationMatrix(np.column_stack([x, np.cross(z, x), z]))
        geom = DrakeCapsule(shape.radius, length) if isinstance(shape, Capsule) else DrakeCylinder(shape.radius, length)
        return RigidTransform(R, 0.5 * (a + b)), geom
    if isinstance(shape, Box):
        return RigidTransform(RollPitchYaw(shape.rpy), np.asarray(shape.center, float)), DrakeBox(*shape.size)
    if isinstance(shape, Ellipsoid):
        return RigidTransform(RollPitchYaw(shape.rpy), np.asarray(shape.center, float)), DrakeEllipsoid(*shape.radii)
    raise TypeError(f"unknown shape {type(shape).__name__}")


# ----- gz-math arithmetic (same operations in the same order) ---------------------------


def _near_zero(s: float) -> bool:
    return abs(s) <= 1e-6  # gz::math::equal's default tolerance


def _normalized(q: _Q) -> _Q:
    w, x, y, z = q
    s = math.sqrt(w * w + x * x + y * y + z * z)
    return _IDENTITY if _near_zero(s) else (w / s, x / s, y / s, z / s)


def _from_rpy(roll: float, pitch: float, yaw: float) -> _Q:
    phi, the, psi = roll / 2.0, pitch / 2.0, yaw / 2.0
    cp, sp, ct, st, cs, ss = math.cos(phi), math.sin(phi), math.cos(the), math.sin(the), math.cos(psi), math.sin(psi)
    return _normalized(
        (
            cp * ct * cs + sp * st * ss,
            sp * ct * cs - cp * st * ss,
            cp * st * cs + sp * ct * ss,
            cp * ct * ss - sp * st * cs,
        )
    )


def _product(a: _Q, b: _Q) -> _Q:
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def _inverse(q: _Q) -> _Q:
    w, x, y, z = q
    s = w * w + x * x + y * y + z * z
    return _IDENTITY if _near_zero(s) else (w / s, -x / s, -y / s, -z / s)


def _cross(a: _V, b: _V) -> _V:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _rotate(q: _Q, v: _V) -> _V:
    """gz-math ``Quaternion * Vector3``."""
    u = (q[1], q[2], q[3])
    uv = _cross(u, v)
    uuv = _cross(u, uv)
    f = 2.0 * q[0]
    return tuple((v[i] + uv[i] * f) + uuv[i] * 2.0 for i in range(3))


@dataclasses.dataclass(frozen=True)
class _Pose:
    p: _V = (0.0, 0.0, 0.0)
    q: _Q = _IDENTITY

    @staticmethod
    def read(numbers: list[float]) -> "_Pose":
        return _Pose(tuple(numbers[:3]), _from_rpy(*numbers[3:]))

    def __mul__(self, other: "_Pose") -> "_Pose":
        tmp = _product(self.q, _product((0.0, *other.p), _inverse(self.q)))
        return _Pose((self.p[0] + tmp[1], self.p[1] + tmp[2], self.p[2] + tmp[3]), _product(self.q, other.q))

    def inverse(self) -> "_Pose":
        inv = _inverse(self.q)
        return _Pose(_rotate(inv, tuple(v * -1.0 for v in self.p)), inv)

    def drake(self) -> RigidTransform:
        w, x, y, z = self.q
        return RigidTransform(Quaternion(w, x, y, z), np.array(self.p))


def _in_model(*chain: _Pose) -> _Pose:
    """A frame's pose in the model frame from its pose-graph edges, its own edge first."""
    pose = _Pose()
    for edge in chain:
        pose = edge * pose
    return pose


def _resolve(frame: tuple[_Pose, ...], to: tuple[_Pose, ...]) -> _Pose:
    return _in_model(*to).inverse() * _in_model(*frame)


def _eigen_normalized(v: _V) -> np.ndarray:
    s = math.sqrt((v[0] * v[0] + v[1] * v[1]) + v[2] * v[2])
    return np.array([v[0] / s, v[1] / s, v[2] / s])


# ----- the character ---------------------------------------------------------------------


@dataclasses.dataclass
class CharacterPoses:
    """Every pose of a character as Drake's SDFormat parser resolves it."""

    X_PF: dict[str, RigidTransform]
    """Each joint's frame F on the parent body P (the parser's X_PJ; X_PI for a universal joint)."""
    X_CM: dict[str, RigidTransform]
    """Each joint's frame M on the child body C."""
    axis: dict[str, np.ndarray]
    """Each revolute joint's axis in its joint frame."""
    X_BG: dict[tuple[str, str, int], RigidTransform]
    """Pose of (body, "visual" | "collision", index) in the body frame."""


def link_pose_numbers(spec: CharacterSpec) -> dict[str, list[float]]:
    """``<pose>`` of each link in the model frame: its centre of mass in the zero pose, body axes = model axes."""
    return {name: written([*p, 0.0, 0.0, 0.0]) for name, p in spec.zero_pose_body_positions().items()}


def joint_pose_numbers(joint: JointSpec) -> list[float]:
    """``<pose relative_to="parent">`` of a joint frame."""
    return pose_numbers(RigidTransform(frame_rotation(joint), np.asarray(joint.position_in_parent, float)))


def shape_pose_numbers(shape: Shape) -> list[float]:
    """``<pose>`` of a visual or collision in its link."""
    return pose_numbers(shape_pose(shape)[0])


def character_poses(spec: CharacterSpec) -> CharacterPoses:
    """Replay Drake's SDFormat parse of ``character_sdf(spec)`` for every joint frame, axis and shape pose."""
    links = {name: _Pose.read(numbers) for name, numbers in link_pose_numbers(spec).items()}
    poses = CharacterPoses({}, {}, {}, {})
    for j in spec.joints:
        joint = (_Pose.read(joint_pose_numbers(j)), links[j.parent])
        X_PJ = _resolve(joint, (links[j.parent],)).drake()
        X_CJ = _resolve(joint, (links[j.child],)).drake()
        # An <axis> is expressed in the joint frame: libsdformat rotates it by the joint
        # frame's pose relative to itself, which is the identity only up to round-off.
        # Drake normalises the result; the written <xyz> enters as is (checked on random axes).
        in_joint = _resolve(joint, joint).q
        if j.type == "revolute":
            poses.axis[j.name] = np.array(_rotate(in_joint, tuple(written(j.axis))))
        if j.type == "universal":
            # Drake builds frame I from the two axes (x, y, x × y) and puts F and M there.
            x, y = (_eigen_normalized(_rotate(in_joint, a)) for a in UNIVERSAL_AXES)
            X_JI = RigidTransform(RotationMatrix(np.column_stack([x, y, np.cross(x, y)])))
            X_PJ, X_CJ = X_PJ @ X_JI, X_CJ @ X_JI
        poses.X_PF[j.name], poses.X_CM[j.name] = X_PJ, X_CJ
    for b in spec.bodies:
        # A visual's pose is resolved relative to its link through the link's own pose, then applied.
        at_link = _resolve((links[b.name],), (links[b.name],))
        for kind, shapes in (("visual", b.volume), ("collision", b.contact or b.volume)):
            for k, shape in enumerate(shapes):
                poses.X_BG[(b.name, kind, k)] = (at_link * _Pose.read(shape_pose_numbers(shape))).drake()
    return poses
