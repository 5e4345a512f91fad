"""Build a character (``CharacterSpec``) into a MultibodyPlant.

All joints are unactuated in the plant: controllers send generalized forces through
the plant's ``applied_generalized_force`` input, and the torque limits of the
character file are applied once, by the controller's torque limiter. Hinge limits
live in the plant; ball and universal joint limits are enforced by clamping
controller targets (Drake's SAP solvers accept limits only on 1-DOF joints).
"""

import dataclasses

import numpy as np
from pydrake.common.eigen_geometry import Quaternion
from pydrake.geometry import CollisionFilterDeclaration, GeometryId, GeometrySet, HalfSpace, SceneGraph
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant
from pydrake.multibody.tree import (
    BallRpyJoint,
    Joint,
    ModelInstanceIndex,
    RevoluteJoint,
    RigidBody,
    RotationalInertia,
    SpatialInertia,
    UniversalJoint,
)

from hydrowalk.model.character import CharacterSpec
from hydrowalk.model.sdformat_poses import character_poses, frame_rotation, shape_pose, written

__all__ = ["CharacterModel", "add_character", "add_ground", "exclude_self_collisions", "frame_rotation", "shape_pose"]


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


def add_character(plant: MultibodyPlant, spec: CharacterSpec, scene_graph: SceneGraph | None = None, name: str | None = None) -> CharacterModel:
    """Add ``spec`` to an unfinalized plant, the same plant Drake parses from ``character_sdf(spec)``.

    Every number goes through the conversion the SDFormat parser applies: the frames,
    joint axes and shape poses of ``character_poses``, inertias by Drake's
    ``SpatialInertia.MakeFromCentralInertia``, colours rounded to float as SDFormat
    stores them, elements registered in the parser's order (per link: visuals, then
    collisions). So a run with the hand-built plant gives bit for bit the metrics of a
    run with the parsed file (tests/test_sdformat.py).
    """
    poses = character_poses(spec)
    instance = plant.AddModelInstance(name or spec.name)
    bodies: dict[str, RigidBody] = {}
    for b in spec.bodies:
        ixx, iyy, izz = written(b.inertia)
        inertia = RotationalInertia(ixx, iyy, izz, 0.0, 0.0, 0.0).ReExpress(_NO_INERTIAL_POSE.rotation())
        M = SpatialInertia.MakeFromCentralInertia(float(b.mass), _NO_INERTIAL_POSE.translation(), inertia)
        bodies[b.name] = plant.AddRigidBody(b.name, instance, M)
    joints: dict[str, Joint] = {}
    frames: dict[str, RotationMatrix] = {}
    for j in spec.joints:
        parent, child = bodies[j.parent], bodies[j.child]
        X_PF, X_CM = poses.X_PF[j.name], poses.X_CM[j.name]
        frames[j.name] = X_PF.rotation()
        # Like the parser: a joint frame that coincides with the parent's body frame is that frame.
        F = parent.body_frame() if X_PF.IsExactlyIdentity() else plant.AddFrame(_fixed_frame(f"{j.name}_parent", parent, X_PF))
        M = plant.AddFrame(_fixed_frame(f"{j.name}_child", child, X_CM))
        if j.type == "revolute":
            joint = RevoluteJoint(j.name, F, M, poses.axis[j.name], j.lower[0], j.upper[0], 0.0)
        elif j.type == "universal":
            joint = UniversalJoint(j.name, F, M, 0.0)
        elif j.type == "ball":
            joint = BallRpyJoint(j.name, F, M, 0.0)
        else:
            raise ValueError(f"joint {j.name}: unknown type {j.type!r}; allowed: revolute, universal, ball")
        joints[j.name] = plant.AddJoint(joint)
    collision_ids: dict[str, list[GeometryId]] = {}
    if scene_graph is not None or plant.geometry_source_is_registered():
        friction = CoulombFriction(spec.friction, spec.friction)
        for b in spec.bodies:
            body = bodies[b.name]
            color = np.asarray(b.color, np.float32).astype(float)
            for k, shape in enumerate(b.volume):
                _, geom = shape_pose(shape)
                plant.RegisterVisualGeometry(body, poses.X_BG[(b.name, "visual", k)], geom, f"{b.name}_visual_{k}", color)
            collision_ids[b.name] = []
            for k, shape in enumerate(b.contact or b.volume):
                _, geom = shape_pose(shape)
                X = poses.X_BG[(b.name, "collision", k)]
                collision_ids[b.name].append(plant.RegisterCollisionGeometry(body, X, geom, f"{b.name}_collision_{k}", friction))
    return CharacterModel(spec, instance, bodies, joints, frames, collision_ids)


_NO_INERTIAL_POSE = RigidTransform(Quaternion(1.0, 0.0, 0.0, 0.0), np.zeros(3))
"""The inertial frame of a link without ``<inertial><pose>``, as Drake reads it."""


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
