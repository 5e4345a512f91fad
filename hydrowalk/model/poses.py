"""Named start poses of the character and the start state of a run."""

from collections.abc import Callable

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context

from hydrowalk.model.plant import CharacterModel


def _standing(model: CharacterModel) -> dict[str, list[float]]:
    """Upright, feet under the hips, arms hanging slightly away from the body."""
    return {
        # Shoulder joint frame J = (x, -z, y): roll about x lowers the T-pose arm.
        "l_shoulder": [-1.45, 0.0, 0.0],
        "r_shoulder": [1.45, 0.0, 0.0],
        "l_elbow": [-0.25],
        "r_elbow": [-0.25],
        # Hips J = (y, z, x): roll = flexion (negative = forward).
        "l_hip": [-0.05, 0.0, 0.0],
        "r_hip": [-0.05, 0.0, 0.0],
        "l_knee": [0.1],
        "r_knee": [0.1],
        # Ankle (about y, then x). Hip + knee + ankle = -0.04 leans the whole body
        # 4 cm forward over flat feet, putting the COM mid-foot, not over the heel.
        "l_ankle": [-0.09, 0.0],
        "r_ankle": [-0.09, 0.0],
    }


def _walking(model: CharacterModel) -> dict[str, list[float]]:
    """Mid-stride: about phase 0.2 of a left-stance step of the reference walk
    (controllers/bip_walk_simbicon.yaml). Left foot flat under the body, right leg
    swinging forward with the knee bent and the toes clear of the floor; the stance
    shank leans 0.07 rad forward, the thigh 0.07 rad back, so the hip is right above
    the ankle; the pelvis leans 0.07 rad forward (stance hip + knee + ankle = -0.07)."""
    pose = _standing(model)
    pose.update(
        {
            "l_hip": [-0.14, 0.0, 0.0],
            "l_knee": [0.14],
            "l_ankle": [-0.07, 0.0],
            "r_hip": [-0.5, 0.0, 0.0],
            "r_knee": [0.85],
            "r_ankle": [-0.25, 0.0],
        }
    )
    return pose


POSES: dict[str, Callable[[CharacterModel], dict[str, list[float]]]] = {"standing": _standing, "walking": _walking}


def pose_positions(plant: MultibodyPlant, model: CharacterModel, pose: str) -> np.ndarray:
    """The character's generalized positions in the named pose (root at the origin, upright).

    The character is the plant's first model instance with DOFs, so its joints'
    global position indices equal its instance indices (checked in add_character).
    """
    q = plant.GetDefaultPositions(model.instance).copy()
    q[:7] = [1, 0, 0, 0, 0, 0, 0]
    for joint, values in POSES[pose](model).items():
        q[model.position_slice(joint)] = values
    return q


def lowest_contact_height(plant: MultibodyPlant, context: Context, model: CharacterModel) -> float:
    """Lowest point of the feet's contact spheres in the world [m]."""
    low = np.inf
    for name in model.spec.feet:
        X_WB = plant.EvalBodyPoseInWorld(context, model.bodies[name])
        for shape in model.spec.body(name).contact:
            center = X_WB @ np.asarray(shape.center, float)
            low = min(low, center[2] - shape.radius)
    return float(low)


def set_start_state(
    plant: MultibodyPlant,
    context: Context,
    model: CharacterModel,
    pose: str,
    x: float = 0.0,
    sagittal_velocity: float = 0.0,
    joint_noise: float = 0.0,
    seed: int = 0,
) -> None:
    """Put the character in ``pose`` with its left foot flat on the floor (z = 0)."""
    rng = np.random.default_rng(seed)
    q = pose_positions(plant, model, pose)
    for spec in model.spec.joints:
        sl = model.position_slice(spec.name)
        q[sl] += rng.normal(0.0, joint_noise, sl.stop - sl.start) if joint_noise > 0 else 0.0
    plant.SetPositions(context, model.instance, q)
    X_WR = plant.EvalBodyPoseInWorld(context, model.root)
    R_WF = plant.EvalBodyPoseInWorld(context, model.bodies["l_foot"]).rotation()
    plant.SetFreeBodyPose(context, model.root, RigidTransform(R_WF.inverse() @ X_WR.rotation(), np.zeros(3)))
    low = lowest_contact_height(plant, context, model)
    com = plant.CalcCenterOfMassPositionInWorld(context, [model.instance])
    # Place the pelvis so the COM projection is at (x, 0): then ``x`` means the same for every pose.
    plant.SetFreeBodyPose(context, model.root, RigidTransform(R_WF.inverse() @ X_WR.rotation(), [x - com[0], -com[1], -low]))
    v = np.zeros(plant.num_velocities(model.instance))
    v[3] = sagittal_velocity
    plant.SetVelocities(context, model.instance, v)
