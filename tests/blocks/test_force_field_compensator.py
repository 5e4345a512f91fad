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


@pytest.mark.parametrize("stance, density, viscosity", [(0, 1000.0, 2.0), (1, 1500.0, 2.0)])
def test_shipped_drag_feed_forward_holds_the_swing_leg_against_the_drag_beyond_water(stance, density, viscosity):
    """paper.yaml's compensator with drag on the swing leg only: on the swing leg's joints its drag
    part is the inverse dynamics of the drag beyond water's, (1 - 1000 / (rho mu)) of the drag's
    generalized forces, so the swing foot is not held back by more than the reference gaits carry
    (docs/ROBUSTNESS.md#shallow-thick-liquid-the-swing-foot-lands-short); in water it is nothing."""
    from pydrake.multibody.math import SpatialForce
    from pydrake.multibody.tree import MultibodyForces

    from hydrowalk.scenario import load_scenario

    config = load_scenario("paper", []).blocks["compensator"]
    alone = build_alone(config)
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    pose_plant(alone, q_extra=np.random.default_rng(2).normal(0, 0.1, plant.num_positions() - 7))
    sk = alone.system.skeleton
    sv_sensors = sensors_of(alone, sk, foot_force=(700.0, 0.0) if stance == 0 else (0.0, 700.0))
    swing = "rl"[stance]
    rng = np.random.default_rng(7)
    n = sk.n_bodies
    drag = np.zeros((n, 3))
    about_parent = np.zeros((n, 3))
    forces = MultibodyForces(plant)
    for part in ("upper_leg", "lower_leg", "foot", "toes"):
        name = f"{swing}_{part}"
        k = sk.body_index[name]
        body = model.bodies[name]
        X = plant.EvalBodyPoseInWorld(pc, body)
        point = X.translation() + rng.normal(0, 0.03, 3)
        drag[k] = rng.normal(0, 60.0, 3)
        body.AddInForce(pc, point - X.translation(), SpatialForce(np.zeros(3), drag[k]), plant.world_frame(), forces)
        joint = next(j for j in model.spec.joints if j.child == name)
        X_P = plant.EvalBodyPoseInWorld(pc, model.bodies[joint.parent])
        about_parent[k] = np.cross(point - X_P @ np.asarray(joint.position_in_parent, float), drag[k])
    zero = np.zeros(plant.num_velocities())
    drag_generalized = plant.CalcInverseDynamics(pc, zero, forces) - plant.CalcInverseDynamics(pc, zero, MultibodyForces(plant))

    def torque(rho: float, mu: float) -> np.ndarray:
        ctx = alone.context()
        alone.fix(ctx, sensors=sv_sensors, gait_phase=[stance, 0.4, 0, 0], drag_force=drag.ravel(), drag_torque_about_parent=about_parent.ravel(),
                  liquid_state=[0.3, rho, mu])
        return alone.eval(ctx, "compensation_torque")

    in_water = torque(1000.0, 1.0)
    legs = np.zeros(plant.num_velocities(), bool)
    for joint in ("hip", "knee", "ankle", "toe"):
        legs[model.velocity_slice(f"{swing}_{joint}")] = True
    share = 1.0 - 1000.0 / (density * viscosity)
    np.testing.assert_allclose((torque(density, viscosity) - in_water)[legs], share * drag_generalized[legs], atol=1e-8)
    assert np.abs(drag_generalized[legs]).max() > 5.0  # the drag's torques on the swing leg are not trivially small
    # Water's own drag is what the reference gaits walk with: nothing of it is fed forward.
    ctx = alone.context()
    alone.fix(ctx, sensors=sv_sensors, gait_phase=[stance, 0.4, 0, 0])
    np.testing.assert_array_equal(in_water, alone.eval(ctx, "compensation_torque"))
