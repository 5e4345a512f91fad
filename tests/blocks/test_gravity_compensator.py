"""!GravityCompensator alone: in a static pose its torques are the plant's gravity generalized forces
(inverse dynamics) on every joint that carries a chain to the pelvis."""

import numpy as np
import pytest

from hydrowalk.control.gravity_compensator import GravityCompensator
from hydrowalk.control.skeleton import GRAVITY
from tests.blocks.harness import build_alone, pose_plant, sensors_of


def stance_leg_dofs(model, stance: int) -> np.ndarray:
    side = "lr"[stance]
    leg = [f"{side}_hip", f"{side}_knee", f"{side}_ankle", f"{side}_toe"]
    mask = np.zeros(6 + sum(model.velocity_slice(j.name).stop - model.velocity_slice(j.name).start for j in model.spec.joints), bool)
    for name in leg:
        if name in model.joints:
            mask[model.velocity_slice(name)] = True
    return mask


@pytest.mark.parametrize("stance", [0, 1])
def test_chains_to_the_pelvis_carry_exactly_the_weight_of_what_they_hold(stance):
    alone = build_alone(GravityCompensator(stance_chain="none"))
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    rng = np.random.default_rng(stance)
    pose_plant(alone, q_extra=rng.normal(0, 0.1, plant.num_positions() - 7))
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors_of(alone, alone.system.skeleton), gait_phase=[stance, 0.5, 0, 0])
    tau = alone.eval(ctx, "compensation_torque")
    gravity = plant.CalcGravityGeneralizedForces(pc)
    leg = stance_leg_dofs(model, stance)
    leg[:6] = True
    np.testing.assert_allclose(tau[~leg], -gravity[~leg], atol=1e-9)
    np.testing.assert_allclose(tau[leg], 0.0, atol=1e-12)


@pytest.mark.parametrize("stance", [0, 1])
def test_through_the_stance_hip_the_whole_upper_body_is_held(stance):
    """'hip': the stance hip also carries everything the pelvis holds: its torque is the weight
    moment about the hip of all bodies outside the stance leg but the pelvis (``include_root``
    off), read from the plant."""
    alone = build_alone(GravityCompensator(stance_chain="hip"))
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    pose_plant(alone, q_extra=np.random.default_rng(7).normal(0, 0.1, plant.num_positions() - 7))
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors_of(alone, alone.system.skeleton), gait_phase=[stance, 0.5, 0, 0])
    tau = alone.eval(ctx, "compensation_torque")
    side = "lr"[stance]
    hip = model.joints[f"{side}_hip"]
    X_WF = hip.frame_on_parent().CalcPoseInWorld(pc)
    leg_bodies = {f"{side}_upper_leg", f"{side}_lower_leg", f"{side}_foot", f"{side}_toes"}
    moment = np.zeros(3)
    for name in model.body_names():
        if name in leg_bodies or name == "pelvis":
            continue
        body = model.bodies[name]
        p = plant.EvalBodyPoseInWorld(pc, body) @ body.default_com()
        moment += np.cross(p - X_WF.translation(), [0.0, 0.0, -body.default_mass() * GRAVITY])
    # The hip's torque on its child (the thigh) balances that moment; the ball joint's
    # generalized forces are its components in the joint frame F.
    expected = X_WF.rotation().matrix().T @ moment
    np.testing.assert_allclose(tau[model.velocity_slice(f"{side}_hip")], expected, atol=1e-9)
