"""Typed description of an articulated character (the project's own model format).

A character file (``hydrowalk/model/bip.yaml``) lists rigid bodies and the joints
between them in Drake axes (z up, x forward, y left). In the zero pose every joint
is at identity and every body frame is parallel to the world frame; each body frame
sits at the body's centre of mass. ``load_character`` reads such a file with
``pydrake.common.yaml.yaml_load_typed``; ``hydrowalk.model.plant`` turns it into a
MultibodyPlant.

Joint coordinates
-----------------
``revolute``  one angle about ``axis`` (parent frame) [rad].
``universal`` Drake ``UniversalJoint``: angle about ``axes[0]`` (parent), then about
              ``axes[1]`` (child) [rad].
``ball``      Drake ``BallRpyJoint`` in a joint frame J whose x, y, z axes are the
              body-frame directions ``frame_axes[0]``, ``[1]``, ``[2]``: q = (roll about
              J x, pitch about J y, yaw about J z), R = Rz(yaw) Ry(pitch) Rx(roll).
              The parametrisation is singular at |pitch| = pi/2, so J y is put on the
              axis that moves least in walking (see docs/MODEL.md).
"""


import dataclasses
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_load_typed

from hydrowalk.geometry import Shape


@dataclasses.dataclass
class BodySpec:
    name: str = ""
    """Body name, unique in the character."""
    mass: float = 1.0
    """Mass [kg]."""
    inertia: list[float] = dataclasses.field(default_factory=lambda: [0.01, 0.01, 0.01])
    """Principal moments of inertia about the COM along the body axes (Ixx, Iyy, Izz) [kg m^2]."""
    volume: list[Shape] = dataclasses.field(default_factory=list)
    """Solid shapes (body frame) that make the body's volume for buoyancy and drag,
    also drawn as the body's visual. They must not overlap each other."""
    contact: list[Shape] = dataclasses.field(default_factory=list)
    """Collision shapes (body frame) against the ground, walls and projectiles."""
    color: list[float] = dataclasses.field(default_factory=lambda: [0.8, 0.7, 0.6, 1.0])
    """Visual colour, RGBA in [0, 1]."""


@dataclasses.dataclass
class JointSpec:
    name: str = ""
    """Joint name, unique in the character."""
    type: str = "revolute"
    """One of ``revolute``, ``universal``, ``ball``."""
    parent: str = ""
    """Parent body name."""
    child: str = ""
    """Child body name."""
    position_in_parent: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    """Joint centre in the parent body frame [m]."""
    position_in_child: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    """Joint centre in the child body frame [m]."""
    axis: list[float] = dataclasses.field(default_factory=lambda: [0.0, 1.0, 0.0])
    """``revolute`` only: rotation axis, unit vector in the parent frame."""
    axes: list[list[float]] = dataclasses.field(default_factory=list)
    """``universal`` only: [parent axis, child axis], unit vectors."""
    frame_axes: list[list[float]] = dataclasses.field(default_factory=list)
    """``ball`` only: the joint frame's x, y, z axes as body-frame unit vectors."""
    lower: list[float] = dataclasses.field(default_factory=list)
    """Lower limit of each joint coordinate [rad]."""
    upper: list[float] = dataclasses.field(default_factory=list)
    """Upper limit of each joint coordinate [rad]."""
    effort_limit: float = 100.0
    """Torque limit applied by the controller to every axis of this joint [N m]."""

    @property
    def num_dofs(self) -> int:
        return {"revolute": 1, "universal": 2, "ball": 3}[self.type]


@dataclasses.dataclass
class CharacterSpec:
    name: str = ""
    """Character name."""
    source: str = ""
    """Where the numbers come from (credit and licence)."""
    root: str = ""
    """Name of the floating base body."""
    bodies: list[BodySpec] = dataclasses.field(default_factory=list)
    """Rigid bodies."""
    joints: list[JointSpec] = dataclasses.field(default_factory=list)
    """Joints, each parent listed before its child."""
    friction: float = 0.8
    """Coulomb friction coefficient of the character's contact shapes (static = dynamic)."""
    feet: list[str] = dataclasses.field(default_factory=list)
    """Bodies allowed to touch the ground while walking (feet and toes)."""

    def body(self, name: str) -> BodySpec:
        for b in self.bodies:
            if b.name == name:
                return b
        raise KeyError(f"character {self.name!r} has no body {name!r}; bodies: {', '.join(b.name for b in self.bodies)}")

    def joint(self, name: str) -> JointSpec:
        for j in self.joints:
            if j.name == name:
                return j
        raise KeyError(f"character {self.name!r} has no joint {name!r}; joints: {', '.join(j.name for j in self.joints)}")

    @property
    def total_mass(self) -> float:
        return float(sum(b.mass for b in self.bodies))

    @property
    def num_joint_dofs(self) -> int:
        return sum(j.num_dofs for j in self.joints)

    def body_volume(self, name: str) -> float:
        return float(sum(s.volume() for s in self.body(name).volume))

    def zero_pose_body_positions(self) -> dict[str, np.ndarray]:
        """World positions of the body COMs in the zero pose with the root at the origin."""
        pos = {self.root: np.zeros(3)}
        for j in self.joints:
            pos[j.child] = pos[j.parent] + np.asarray(j.position_in_parent) - np.asarray(j.position_in_child)
        return pos


BIP_PATH = Path(__file__).with_name("bip.yaml")


def load_character(path: Path | str = BIP_PATH) -> CharacterSpec:
    """Read a character file (default: the Bip)."""
    return yaml_load_typed(schema=CharacterSpec, filename=str(path))
