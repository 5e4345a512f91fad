"""Projectile balls that push the character through real contact (paper: 5 kg at 5.4–6 m/s).

Each scheduled push adds a free sphere to the plant. Until its launch time the ball
rests on the floor far from the character; at the launch time the runner places it
``launch_distance`` away from the target body, on the side named by ``direction``,
with a horizontal velocity of ``speed`` toward where the body will be after the
flight time, plus the vertical velocity that makes it arrive at the body's height.
"""

import dataclasses
import math

import numpy as np
from pydrake.geometry import Sphere as DrakeSphere
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialVelocity
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant
from pydrake.multibody.tree import RigidBody, SpatialInertia
from pydrake.systems.framework import Context

DIRECTIONS = ("front", "back", "left", "right")
GRAVITY = 9.81


@dataclasses.dataclass
class Push:
    """A ball thrown at the character."""

    time: float = 5.0
    """Launch time [s]; the ball meets the body about launch_distance / speed later. Default 5."""
    mass: float = 5.0
    """Ball mass [kg]. Default 5."""
    radius: float = 0.1
    """Ball radius [m]. Default 0.1."""
    speed: float = 5.4
    """Horizontal speed of the ball [m/s]. Default 5.4."""
    direction: str = "front"
    """Side the ball comes from, in the character's frame: front, back, left, right. Default front."""
    target: str = "torso"
    """Body the ball is aimed at. Default torso."""
    launch_distance: float = 1.0
    """Horizontal distance from the target body's centre at launch [m]. Default 1."""


@dataclasses.dataclass
class Ball:
    push: Push
    body: RigidBody
    index: int


def direction_vector(direction: str, heading: float) -> np.ndarray:
    """Unit horizontal vector pointing from the character toward the ball's side."""
    local = {"front": (1.0, 0.0), "back": (-1.0, 0.0), "left": (0.0, 1.0), "right": (0.0, -1.0)}[direction]
    c, s = math.cos(heading), math.sin(heading)
    return np.array([c * local[0] - s * local[1], s * local[0] + c * local[1], 0.0])


def parking_position(index: int, radius: float) -> np.ndarray:
    return np.array([-40.0 - 2.0 * index, 40.0, radius])


def add_balls(plant: MultibodyPlant, pushes: list[Push], friction: float = 0.8) -> list[Ball]:
    """Add one free sphere per push (before Finalize)."""
    balls = []
    for i, push in enumerate(pushes):
        instance = plant.AddModelInstance(f"ball_{i}")
        body = plant.AddRigidBody(f"ball_{i}", instance, SpatialInertia.SolidSphereWithMass(push.mass, push.radius))
        shape = DrakeSphere(push.radius)
        plant.RegisterCollisionGeometry(body, RigidTransform(), shape, f"ball_{i}", CoulombFriction(friction, friction))
        plant.RegisterVisualGeometry(body, RigidTransform(), shape, f"ball_{i}_visual", np.array([0.9, 0.35, 0.1, 1.0]))
        balls.append(Ball(push, body, i))
    return balls


def park_balls(plant: MultibodyPlant, context: Context, balls: list[Ball]) -> None:
    for ball in balls:
        plant.SetFreeBodyPose(context, ball.body, RigidTransform(parking_position(ball.index, ball.push.radius)))
        plant.SetFreeBodySpatialVelocity(context, ball.body, SpatialVelocity(np.zeros(3), np.zeros(3)))


def launch(plant: MultibodyPlant, context: Context, ball: Ball, target: RigidBody, heading: float) -> dict:
    """Place and throw ``ball`` at ``target``; returns the push record for the metrics."""
    push = ball.push
    X_WT = plant.EvalBodyPoseInWorld(context, target)
    v_WT = plant.EvalBodySpatialVelocityInWorld(context, target).translational()
    flight = push.launch_distance / push.speed
    aim = X_WT.translation() + flight * np.array([v_WT[0], v_WT[1], 0.0])
    side = direction_vector(push.direction, heading)
    start = aim + push.launch_distance * side
    start[2] = aim[2]
    velocity = -push.speed * side
    velocity[2] = 0.5 * GRAVITY * flight
    plant.SetFreeBodyPose(context, ball.body, RigidTransform(start))
    plant.SetFreeBodySpatialVelocity(context, ball.body, SpatialVelocity(np.zeros(3), velocity))
    return {
        "time": float(context.get_time()),
        "speed": push.speed,
        "mass": push.mass,
        "direction": push.direction,
        "target": push.target,
        "predicted_arrival": float(context.get_time() + flight),
    }
