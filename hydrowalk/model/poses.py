"""Named start poses of the character and the start state of a run."""

from collections.abc import Callable

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable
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
        # Hips J = (y, -x, z): roll = flexion (negative = forward), pitch = adduction, yaw = twist.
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
    stance_foot_at_rest: bool = False,
) -> None:
    """Put the character in ``pose`` with its left foot flat on the floor (z = 0), moving forward at
    ``sagittal_velocity``: every body at that speed, or with ``stance_foot_at_rest`` the left foot
    still and the centre of mass at that speed (``stance_leg_velocities``)."""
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
    if stance_foot_at_rest and sagittal_velocity != 0.0:
        v = stance_leg_velocities(plant, context, model, sagittal_velocity)
    else:
        v = np.zeros(plant.num_velocities(model.instance))
        v[3] = sagittal_velocity
    plant.SetVelocities(context, model.instance, v)


def stance_leg_velocities(plant: MultibodyPlant, context: Context, model: CharacterModel, com_speed: float, stance: str = "l") -> np.ndarray:
    """Generalized velocities of a step under way: the stance foot (``stance`` side) at rest on the
    floor, the pelvis translating forward without turning, the other leg and the upper body moving
    with the pelvis, and the stance hip, knee and ankle turning so that the foot stays still; the
    pelvis's speed is the one that puts the centre of mass at ``com_speed`` forward [m/s].

    A start where every body moves at the walking speed slides the loaded stance foot forward
    and drags it through the liquid; here the leg vaults over a foot that is already planted."""
    nv = plant.num_velocities(model.instance)
    world = plant.world_frame()
    J_foot = plant.CalcJacobianSpatialVelocity(
        context, JacobianWrtVariable.kV, model.bodies[f"{stance}_foot"].body_frame(), np.zeros(3), world, world
    )[:, :nv]
    leg = np.concatenate([np.arange(nv)[model.velocity_slice(f"{stance}_{j}")] for j in ("hip", "knee", "ankle")])
    base = np.zeros(nv)
    base[3] = 1.0
    v = base.copy()
    v[leg] = np.linalg.solve(J_foot[:, leg], -J_foot @ base)
    J_com = plant.CalcJacobianCenterOfMassTranslationalVelocity(context, [model.instance], JacobianWrtVariable.kV, world, world)[:, :nv]
    return v * (com_speed / float(J_com[0] @ v))
