"""Build a character (``CharacterSpec``) into a MultibodyPlant.

All joints are unactuated in the plant: controllers send generalized forces through
the plant's ``applied_generalized_force`` input, and the torque limits of the
character file are applied once, by the controller's torque limiter. Hinge limits
live in the plant; ball and universal joint limits are enforced by clamping
controller targets (Drake's SAP solvers accept limits only on 1-DOF joints).
"""

import dataclasses
import math

import numpy as np
from pydrake.geometry import Box as DrakeBox
from pydrake.geometry import Capsule as DrakeCapsule
from pydrake.geometry import CollisionFilterDeclaration, GeometryId, GeometrySet, HalfSpace, SceneGraph
from pydrake.geometry import Cylinder as DrakeCylinder
from pydrake.geometry import Ellipsoid as DrakeEllipsoid
from pydrake.geometry import Sphere as DrakeSphere
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant
from pydrake.multibody.tree import (
    BallRpyJoint,
    Joint,
    ModelInstanceIndex,
    RevoluteJoint,
    RigidBody,
    RotationalInertia,
    SpatialInertia,
    UnitInertia,
    UniversalJoint,
)

from hydrowalk.geometry import Box, Capsule, Cylinder, Ellipsoid, Shape, Sphere
from hydrowalk.model.character import CharacterSpec, JointSpec


@dataclasses.dataclass
class CharacterModel:
    """Handles and index arrays of a character inside a finalized plant."""

    spec: CharacterSpec
    instance: ModelInstanceIndex
    bodies: dict[str, RigidBody]
    joints: dict[str, Joint]
    joint_frames: dict[str, RotationMatrix]
    """Rotation of each joint frame F (= M at zero) relative to its parent body frame."""
    collision_ids: dict[str, list[GeometryId]]

    @property
    def root(self) -> RigidBody:
        return self.bodies[self.spec.root]

    def body_names(self) -> list[str]:
        return [b.name for b in self.spec.bodies]

    def velocity_slice(self, joint: str) -> slice:
        j = self.joints[joint]
        return slice(j.velocity_start(), j.velocity_start() + j.num_velocities())

    def position_slice(self, joint: str) -> slice:
        j = self.joints[joint]
        return slice(j.position_start(), j.position_start() + j.num_positions())

    def effort_limits(self, nv: int) -> np.ndarray:
        """Per-velocity torque limits [N m]; the floating base gets 0 (unactuated)."""
        limits = np.zeros(nv)
        for spec in self.spec.joints:
            limits[self.velocity_slice(spec.name)] = spec.effort_limit
        return limits


def frame_rotation(spec: JointSpec) -> RotationMatrix:
    """Joint frame orientation in the parent body frame (zero pose: parent = child axes)."""
    if spec.type == "revolute":
        return RotationMatrix()
    if spec.type == "universal":
        x = np.asarray(spec.axes[0], float)
        y = np.asarray(spec.axes[1], float)
    else:
        x = np.asarray(spec.frame_axes[0], float)
        y = np.asarray(spec.frame_axes[1], float)
    z = np.cross(x, y)
    return RotationMatrix(np.column_stack([x, y, z]))


def shape_pose(shape: Shape) -> tuple[RigidTransform, object]:
    """Drake geometry and its pose in the body frame for one of our primitives."""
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


def add_character(plant: MultibodyPlant, spec: CharacterSpec, scene_graph: SceneGraph | None = None, name: str | None = None) -> CharacterModel:
    """Add ``spec`` to an unfinalized plant; call ``finalize_character`` after Finalize()."""
    instance = plant.AddModelInstance(name or spec.name)
    bodies: dict[str, RigidBody] = {}
    for b in spec.bodies:
        inertia = RotationalInertia(*b.inertia)
        body = plant.AddRigidBody(b.name, instance, SpatialInertia(b.mass, np.zeros(3), UnitInertia(*(np.asarray(b.inertia) / b.mass))))
        assert math.isclose(inertia.get_moments()[0], b.inertia[0])
        bodies[b.name] = body
    joints: dict[str, Joint] = {}
    frames: dict[str, RotationMatrix] = {}
    for j in spec.joints:
        parent, child = bodies[j.parent], bodies[j.child]
        R = frame_rotation(j)
        frames[j.name] = R
        X_PF = RigidTransform(R, np.asarray(j.position_in_parent, float))
        X_CM = RigidTransform(R, np.asarray(j.position_in_child, float))
        F = plant.AddFrame(_fixed_frame(f"{j.name}_parent", parent, X_PF))
        M = plant.AddFrame(_fixed_frame(f"{j.name}_child", child, X_CM))
        if j.type == "revolute":
            joint = RevoluteJoint(j.name, F, M, np.asarray(j.axis, float))
            joint.set_position_limits([j.lower[0]], [j.upper[0]])
        elif j.type == "universal":
            joint = UniversalJoint(j.name, F, M)
        elif j.type == "ball":
            joint = BallRpyJoint(j.name, F, M)
        else:
            raise ValueError(f"joint {j.name}: unknown type {j.type!r}; allowed: revolute, universal, ball")
        joints[j.name] = plant.AddJoint(joint)
    collision_ids: dict[str, list[GeometryId]] = {}
    if scene_graph is not None or plant.geometry_source_is_registered():
        friction = CoulombFriction(spec.friction, spec.friction)
        for b in spec.bodies:
            body = bodies[b.name]
            collision_ids[b.name] = []
            shapes = b.contact if b.contact else b.volume
            for k, shape in enumerate(shapes):
                X, geom = shape_pose(shape)
                collision_ids[b.name].append(plant.RegisterCollisionGeometry(body, X, geom, f"{b.name}_collision_{k}", friction))
            for k, shape in enumerate(b.volume):
                X, geom = shape_pose(shape)
                plant.RegisterVisualGeometry(body, X, geom, f"{b.name}_visual_{k}", np.asarray(b.color, float))
    return CharacterModel(spec, instance, bodies, joints, frames, collision_ids)


def _fixed_frame(name: str, body: RigidBody, X: RigidTransform):
    from pydrake.multibody.tree import FixedOffsetFrame

    return FixedOffsetFrame(name, body.body_frame(), X)


def exclude_self_collisions(scene_graph: SceneGraph, model: CharacterModel) -> None:
    """Paper section 7: collisions between the character's own limbs are ignored."""
    ids = [g for gs in model.collision_ids.values() for g in gs]
    if ids:
        scene_graph.collision_filter_manager().Apply(CollisionFilterDeclaration().ExcludeWithin(GeometrySet(ids)))


def add_ground(plant: MultibodyPlant, friction: float) -> GeometryId:
    return plant.RegisterCollisionGeometry(
        plant.world_body(), RigidTransform(), HalfSpace(), "ground", CoulombFriction(friction, friction)
    )
