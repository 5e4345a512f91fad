"""!ForceFieldCompensator alone: on dry ground the same torques as gravity compensation by inverse
dynamics; with buoyancy fed in, the buoyancy's generalized forces come off."""

import numpy as np
import pytest
from pydrake.multibody.tree import JacobianWrtVariable

from hydrowalk.control.force_field_compensator import ForceFieldCompensator
from tests.blocks.harness import build_alone, pose_plant, sensors_of


def leg_mask(model, stance: int, nv: int) -> np.ndarray:
    mask = np.zeros(nv, bool)
    mask[:6] = True
    for joint in ("hip", "knee", "ankle", "toe"):
        name = f"{'lr'[stance]}_{joint}"
        if name in model.joints:
            mask[model.velocity_slice(name)] = True
    return mask


@pytest.mark.parametrize("stance", [0, 1])
def test_chains_to_the_pelvis_cancel_gravity_and_buoyancy(stance):
    alone = build_alone(ForceFieldCompensator(stance_chain="none"))
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    pose_plant(alone, q_extra=np.random.default_rng(4).normal(0, 0.1, plant.num_positions() - 7))
    ctx = alone.context()
    sk = alone.system.skeleton
    alone.fix(ctx, sensors=sensors_of(alone, sk), gait_phase=[stance, 0.5, 0, 0])
    free = ~leg_mask(model, stance, plant.num_velocities())
    gravity = plant.CalcGravityGeneralizedForces(pc)
    np.testing.assert_allclose(alone.eval(ctx, "compensation_torque")[free], -gravity[free], atol=1e-9)
    # Buoyancy: an upward force at each body's centre of buoyancy. Its generalized forces come from
    # the plant's Jacobians at those points; the compensator removes them (gain 1).
    rng = np.random.default_rng(9)
    n = sk.n_bodies
    lift = np.zeros((n, 3))
    lift[:, 2] = rng.uniform(1.0, 40.0, n)
    centres = np.zeros((n, 3))
    buoyancy_generalized = np.zeros(plant.num_velocities())
    for i, name in enumerate(model.body_names()):
        body = model.bodies[name]
        offset = rng.normal(0, 0.02, 3)
        X = plant.EvalBodyPoseInWorld(pc, body)
        centres[i] = X.translation() + offset
        J = plant.CalcJacobianTranslationalVelocity(
            pc, JacobianWrtVariable.kV, body.body_frame(), X.inverse() @ centres[i], plant.world_frame(), plant.world_frame()
        )
        buoyancy_generalized += J.T @ lift[i]
    alone.fix(ctx, buoyancy_force=lift.ravel(), buoyancy_center=centres.ravel())
    np.testing.assert_allclose(alone.eval(ctx, "compensation_torque")[free], -(gravity + buoyancy_generalized)[free], atol=1e-8)
