"""Joint torques read along world axes, and the swing hip's twist parts, for the step-analysis tools.

``axis_torque`` turns a joint's generalized forces into a world torque vector and projects it;
``twist_parts`` re-evaluates ``!PdTracking`` with its twist bounds and yaw hand-over switched off,
one at a time, so that a sample shows what each of them adds on the thigh's long axis.
"""

import dataclasses
import math

import numpy as np


def axis_torque(plant, pc, model, joint: str, tau: np.ndarray, axis: np.ndarray) -> float:
    """The joint's torque (generalized forces ``tau`` of its DOFs) as a world vector, on the world ``axis``."""
    j = plant.GetJointByName(joint, model.instance)
    vs = model.velocity_slice(joint)
    X_WF = j.frame_on_parent().CalcPoseInWorld(pc)
    t = tau[vs]
    spec = model.spec.joint(joint)
    if spec.type == "ball":
        world = X_WF.rotation().matrix() @ t
    else:
        # universal: the first axis fixed in the parent, the second in the child
        axes = np.asarray(spec.axes, float)
        R_P = j.parent_body().EvalPoseInWorld(pc).rotation().matrix()
        R_C = j.child_body().EvalPoseInWorld(pc).rotation().matrix()
        world = t[0] * (R_P @ axes[0]) + t[1] * (R_C @ axes[1])
    return float(world @ axis)


def dof_names(plant, model) -> list[str]:
    """A name per generalized velocity: the joint's, with the DOF's index for a joint of more than one."""
    names = [""] * plant.num_velocities()
    for spec in model.spec.joints:
        vs = model.velocity_slice(spec.name)
        for k, i in enumerate(range(vs.start, vs.stop)):
            names[i] = spec.name if vs.stop - vs.start == 1 else f"{spec.name}[{k}]"
    return names


def twist_parts(pd, root) -> dict:
    """The swing hip's PD torque on the thigh's long axis with and without the stance hip's yaw excess,
    the stance hip's yaw make-up before the sole's grip bound (world z) [N m], and the thigh's twist
    rate relative to the pelvis [rad/s]."""
    context = pd.GetMyContextFromRoot(root)
    inputs = [pd.GetInputPort(n).Eval(context) for n in ("sensors", "gait_phase", "joint_targets", "swing_leg_targets")]
    sensors, phase = inputs[0], inputs[1]
    port = pd.GetInputPort("buoyancy_force")
    buoyancy = port.Eval(context) if pd.has_input(port, context) else None
    cfg, sk = pd._cfg, pd.skeleton
    stance = round(float(phase[0]))
    swing_hip, stance_hip = pd._hips[1 - stance], pd._hips[stance]
    sv = pd._sl.unpack(sensors)
    thigh = sk.child[swing_hip]
    axis = sv.R[thigh][:, 2]
    parts = {}
    unbounded = {"swing_twist_excess_bound": math.inf, "shallow_swing_twist_excess_bound": math.inf}
    for name, change in (
        ("with", {}),
        ("unbounded", unbounded),
        ("own", {"yaw_excess_to_swing_hip": False}),
        ("plain", {"yaw_grip": 0.0, "yaw_grip_flat": 0.0, "stance_foot_yaw_damping": 0.0}),
    ):
        pd._cfg = dataclasses.replace(cfg, **change)
        parts[name] = pd.joint_torques(*inputs, buoyancy)
    pd._cfg = cfg
    return {
        "swing_twist_pd": round(float(parts["with"][swing_hip] @ axis), 1),
        "swing_twist_own_pd": round(float(parts["own"][swing_hip] @ axis), 1),
        "swing_twist_unbounded_pd": round(float(parts["unbounded"][swing_hip] @ axis), 1),
        "weight_share": round(pd.weight_share(buoyancy), 5),
        "shallow_bound": int(
            math.isfinite(cfg.shallow_swing_twist_excess_bound) and pd.twist_bound(buoyancy) == cfg.shallow_swing_twist_excess_bound
        ),
        "stance_yaw_makeup": round(float(parts["plain"][stance_hip][2]), 1),
        "swing_twist_rate": round(float((sv.w[thigh] - sv.w[sk.root_body]) @ axis), 2),
    }


def leg_drag_twist(plant, pc, model, liquid_block, drag: np.ndarray, drag_torque: np.ndarray, side: str) -> float:
    """The liquid's drag moment on the leg ``side`` (thigh, shank, foot, toes) about its hip, on the
    thigh's long axis (world) [N m]: each body's drag torque about its parent joint plus the lever of
    that joint from the hip times the body's drag force."""
    hip = plant.GetJointByName(f"{side}_hip", model.instance).frame_on_child().CalcPoseInWorld(pc).translation()
    thigh = model.bodies[f"{side}_upper_leg"]
    axis = plant.EvalBodyPoseInWorld(pc, thigh).rotation().matrix()[:, 2]
    rows = [int(i) for i in liquid_block.body_indices]
    total = np.zeros(3)
    for spec in model.spec.joints:
        if not spec.child.startswith(f"{side}_") or spec.child.endswith("_arm"):
            continue
        row = rows.index(int(model.bodies[spec.child].index()))
        origin = plant.GetJointByName(spec.name, model.instance).frame_on_child().CalcPoseInWorld(pc).translation()
        total += drag_torque[row] + np.cross(origin - hip, drag[row])
    return float(total @ axis)


def thigh_axis_torque(plant, pc, model, side: str, tau: np.ndarray) -> float:
    """The hip ``side``'s torque (generalized forces ``tau``) on its thigh's long axis (world) [N m]."""
    axis = plant.EvalBodyPoseInWorld(pc, model.bodies[f"{side}_upper_leg"]).rotation().matrix()[:, 2]
    return axis_torque(plant, pc, model, f"{side}_hip", tau, axis)
