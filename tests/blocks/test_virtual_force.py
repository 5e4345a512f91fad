"""!VirtualForce alone: the force by hand from the COM state, its torques the Jacobian transpose
of the chains' mass-weighted points (finite differences on the plant)."""

import numpy as np
import pytest

from hydrowalk.control.virtual_force import VirtualForce
from tests.blocks.harness import build_alone, chain_force_by_finite_differences, pose_plant, sensors_of

UNFILTERED = dict(max_ankle_roll=1e9, max_ankle_pitch=1e9, min_heel_share=0.0, toe_force=0.0, max_sagittal=1e4, max_coronal=1e4)


def walking_state(alone, stance: int, com_velocity=(0.4, 0.05, 0.0)):
    plant = alone.plant
    v = np.zeros(plant.num_velocities())
    v[3:6] = com_velocity
    pose_plant(alone, q_extra=np.random.default_rng(5).normal(0, 0.08, plant.num_positions() - 7), v=v)
    force = (700.0, 0.0) if stance == 0 else (0.0, 700.0)
    heel_toe = (350.0, 350.0, 0.0, 0.0) if stance == 0 else (0.0, 0.0, 350.0, 350.0)
    return sensors_of(alone, alone.system.skeleton, foot_force=force, heel_toe_force=heel_toe)


@pytest.mark.parametrize("stance", [0, 1])
def test_force_is_the_speed_and_position_law_times_the_mass(stance):
    cfg = VirtualForce(**UNFILTERED, step_integral_sagittal=0.0, step_integral_coronal=0.0)
    alone = build_alone(cfg)
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    sensors = walking_state(alone, stance)
    target = np.array([0.6, 0.02, 0.14])
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors, gait_phase=[stance, 0.5, 0, 0], target=target)
    F = alone.eval(ctx, "virtual_force")
    mass = plant.CalcTotalMass(pc, [model.instance])
    com = plant.CalcCenterOfMassPositionInWorld(pc, [model.instance])
    vcom = plant.CalcCenterOfMassTranslationalVelocityInWorld(pc, [model.instance])
    yaw = np.arctan2(*plant.EvalBodyPoseInWorld(pc, model.root).rotation().matrix()[[1, 0], 0])
    c, s = np.cos(yaw), np.sin(yaw)
    Rh = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    foot = plant.EvalBodyPoseInWorld(pc, model.bodies[("l_foot", "r_foot")[stance]]).translation()
    d, v = Rh.T @ (com - foot), Rh.T @ vcom
    d_des = (-1.0 if stance == 0 else 1.0) * 0.5 * target[2] * cfg.coronal_com_offset
    expected = Rh @ [cfg.kv_sagittal * (target[0] - v[0]) * mass, (cfg.kd_coronal * (d_des - d[1]) + cfg.kv_coronal * (target[1] - v[1])) * mass, 0]
    np.testing.assert_allclose(F, expected, rtol=1e-9, atol=1e-9)
    # An unloaded stance foot: no force, no torque.
    alone.fix(ctx, sensors=walking_state(alone, 1 - stance))
    assert not np.any(alone.eval(ctx, "virtual_force")) and not np.any(alone.eval(ctx, "velocity_torque"))


def test_bounds_clamp_the_force():
    alone = build_alone(VirtualForce(max_sagittal=60.0, max_coronal=100.0))
    ctx = alone.context()
    alone.fix(ctx, sensors=walking_state(alone, 0, com_velocity=(2.0, -1.0, 0.0)), gait_phase=[0, 0.5, 0, 0], target=[0.3, 0.0, 0.1])
    F = alone.eval(ctx, "virtual_force")
    assert F[0] == pytest.approx(-60.0, abs=1.0) and abs(np.hypot(F[0], F[1])) <= np.hypot(60.0, 100.0) + 1e-9


@pytest.mark.parametrize("stance", [0, 1])
def test_torques_are_the_jacobian_transpose_of_the_chain_points(stance):
    alone = build_alone(VirtualForce(**UNFILTERED, back_share=1.0))
    model = alone.model
    sensors = walking_state(alone, stance, com_velocity=(0.0, 0.0, 0.0))
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors, gait_phase=[stance, 0.5, 0, 0], target=[0.6, 0.1, 0.14])
    F = alone.eval(ctx, "virtual_force")
    tau = alone.eval(ctx, "velocity_torque")
    side = "lr"[stance]
    names = [f"{side}_lower_leg", f"{side}_upper_leg", "pelvis", "torso"]
    masses = {n: model.bodies[n].default_mass() for n in names}
    total = sum(masses.values())
    chain = {n: m / total for n, m in masses.items()}
    foot = f"{side}_foot"
    for joint in (f"{side}_ankle", f"{side}_knee"):
        expected = chain_force_by_finite_differences(alone, joint, chain, F, foot)
        np.testing.assert_allclose(tau[model.velocity_slice(joint)], expected, atol=1e-5, err_msg=joint)
    back = chain_force_by_finite_differences(alone, "pelvis_torso", {"torso": chain["torso"]}, F, foot)
    np.testing.assert_allclose(tau[model.velocity_slice("pelvis_torso")], back, atol=1e-5)
    # Nothing on the swing leg or the arms.
    other = "rl"[stance]
    for joint in (f"{other}_hip", f"{other}_knee", f"{other}_ankle", "l_shoulder", "r_elbow"):
        np.testing.assert_array_equal(tau[model.velocity_slice(joint)], 0.0)


def test_step_integral_moves_the_speed_offset_by_the_steps_mean_error():
    """A step walked 0.1 m/s slower than the target and 0.05 m/s to the right: at the strike the
    offset moves by k_step x the step's mean error per axis, and the force then aims at target + offset."""
    cfg = VirtualForce(**UNFILTERED, step_integral_sagittal=0.3, step_integral_coronal=0.2)
    alone = build_alone(cfg)
    sensors = walking_state(alone, 0, com_velocity=(0.5, -0.05, 0.0))
    ctx = alone.context()
    target = np.array([0.6, 0.0, 0.1])
    alone.fix(ctx, sensors=sensors, target=target)
    for phi in np.linspace(0.0, 0.95, 40):
        alone.fix(ctx, gait_phase=[0, phi, 0, 0])
        alone.latch(ctx)
    np.testing.assert_array_equal(alone.eval(ctx, "speed_offset"), 0.0)
    alone.fix(ctx, gait_phase=[1, 0.0, 1, 1])
    alone.latch(ctx)
    np.testing.assert_allclose(alone.eval(ctx, "speed_offset"), [0.3 * 0.1, 0.2 * 0.05], atol=1e-12)
    # With the offset, the force is the one for a target moved by it.
    shifted = build_alone(cfg)
    sctx = shifted.context()
    shifted.fix(sctx, sensors=sensors, gait_phase=[0, 0.5, 0, 0], target=target + np.array([0.03, 0.01, 0.0]))
    alone.fix(ctx, gait_phase=[0, 0.5, 0, 0])
    np.testing.assert_allclose(alone.eval(ctx, "virtual_force"), shifted.eval(sctx, "virtual_force"), atol=1e-9)
