"""!LearnedVelocityTuner alone: the force from the learned target by hand, its torques the Jacobian
transpose of the chain points (finite differences on the plant), eq. (1) and K_off through its state."""

import numpy as np
import pytest

from hydrowalk.control.learned_velocity_tuner import LearnedVelocityTuner
from tests.blocks.harness import build_alone, chain_force_by_finite_differences, pose_plant, sensors_of

UNFILTERED = dict(max_ankle_roll=1e9, max_ankle_pitch=1e9, min_heel_share=0.0, toe_force=0.0, max_sagittal=1e4, max_coronal=1e4)


def loaded(alone, stance: int, com_velocity=(0.4, 0.05, 0.0), noise: float = 0.08):
    plant = alone.plant
    v = np.zeros(plant.num_velocities())
    v[3:6] = com_velocity
    pose_plant(alone, q_extra=np.random.default_rng(11).normal(0, noise, plant.num_positions() - 7), v=v)
    force = (700.0, 0.0) if stance == 0 else (0.0, 700.0)
    heel_toe = (350.0, 350.0, 0.0, 0.0) if stance == 0 else (0.0, 0.0, 350.0, 350.0)
    return sensors_of(alone, alone.system.skeleton, foot_force=force, heel_toe_force=heel_toe)


@pytest.mark.parametrize("stance", [0, 1])
def test_before_any_step_is_learned_the_force_drives_towards_the_target(stance):
    cfg = LearnedVelocityTuner(**UNFILTERED, coronal_lean=0.03)
    alone = build_alone(cfg)
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    ctx = alone.context()
    target = np.array([0.6, 0.04, 0.12])
    alone.fix(ctx, sensors=loaded(alone, stance), gait_phase=[stance, 0.4, 0, 0], target=target)
    alone.latch(ctx)  # the first tick starts the curves at the target (relative curves: 0)
    F = alone.eval(ctx, "virtual_force")
    mass = plant.CalcTotalMass(pc, [model.instance])
    com = plant.CalcCenterOfMassPositionInWorld(pc, [model.instance])
    v = plant.CalcCenterOfMassTranslationalVelocityInWorld(pc, [model.instance])
    R = plant.EvalBodyPoseInWorld(pc, model.root).rotation().matrix()
    yaw = np.arctan2(R[1, 0], R[0, 0])
    c, s = np.cos(yaw), np.sin(yaw)
    foot = plant.EvalBodyPoseInWorld(pc, model.bodies[("l_foot", "r_foot")[stance]]).translation()
    sign = 1.0 if stance == 0 else -1.0
    # The stance-mirrored heading frame: coronal axes flipped in right stance.
    d1 = sign * (-s * (com - foot)[0] + c * (com - foot)[1])
    v0, v1 = c * v[0] + s * v[1], sign * (-s * v[0] + c * v[1])
    a_sag = cfg.kv_sagittal * (target[0] - v0)
    a_cor = cfg.kd_coronal * (-0.5 * target[2] * cfg.coronal_com_offset - d1) + cfg.kv_coronal * (sign * target[1] - cfg.coronal_lean - v1)
    f = np.array([a_sag * mass, sign * a_cor * mass])
    np.testing.assert_allclose(F, [c * f[0] - s * f[1], s * f[0] + c * f[1], 0.0], rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("stance", [0, 1])
def test_torques_are_the_jacobian_transpose_of_the_chain_points(stance):
    alone = build_alone(LearnedVelocityTuner(**UNFILTERED, back_reaction_at_hip=False))
    model = alone.model
    ctx = alone.context()
    alone.fix(ctx, sensors=loaded(alone, stance, com_velocity=(0.0, 0.0, 0.0)), gait_phase=[stance, 0.5, 0, 0], target=[0.6, 0.1, 0.12])
    F = alone.eval(ctx, "virtual_force")
    tau = alone.eval(ctx, "velocity_torque")
    side = "lr"[stance]
    legs = [f"{side}_lower_leg", f"{side}_upper_leg", "pelvis"]
    total = sum(model.bodies[n].default_mass() for n in [*legs, "torso"])
    chain = {n: model.bodies[n].default_mass() / total for n in legs}
    for joint in (f"{side}_ankle", f"{side}_knee", f"{side}_hip"):
        expected = chain_force_by_finite_differences(alone, joint, chain, F, f"{side}_foot")
        np.testing.assert_allclose(tau[model.velocity_slice(joint)], expected, atol=1e-5, err_msg=joint)
    back = chain_force_by_finite_differences(alone, "pelvis_torso", {"torso": model.bodies["torso"].default_mass() / total}, F, f"{side}_foot")
    np.testing.assert_allclose(tau[model.velocity_slice("pelvis_torso")], back, atol=1e-5)
    for joint in ("rl"[stance] + "_hip", "l_shoulder", "torso_head"):
        np.testing.assert_array_equal(tau[model.velocity_slice(joint)], 0.0)


@pytest.mark.parametrize("shape_only", [True, False])
def test_one_step_slower_than_the_target_moves_k_off_by_the_lag_and_the_curve_by_its_rule(shape_only):
    """A step 0.05 m/s slower on average than the 0.6 m/s target, faster mid-step than at its
    ends, then a strike: K_off grows by K_evo x the mean lag; the relative sagittal curve takes eq. (1)
    towards the observed key points minus the target, or, with ``sagittal_curve_shape_only``, towards
    them minus their own mean, its mean then put back at 0; no recovery step (Delta_avg < threshold)."""
    cfg = LearnedVelocityTuner(max_sagittal=1e4, max_coronal=1e4, sagittal_curve_shape_only=shape_only)
    alone = build_alone(cfg)
    k = cfg.key_points
    ctx = alone.context()
    target = [0.6, 0.0, 0.1]
    alone.fix(ctx, target=target)
    phis = np.linspace(0.0, 1.0, k)
    speeds = 0.55 + 0.06 * (np.sin(np.pi * phis) - 2.0 / np.pi)
    seen = []
    for phi, speed in zip(phis, speeds, strict=True):
        alone.fix(ctx, sensors=loaded(alone, 0, com_velocity=(speed, 0.0, 0.0), noise=0.0), gait_phase=[0, phi, 0, 0])
        seen.append(alone.plant.CalcCenterOfMassTranslationalVelocityInWorld(alone.plant_context, [alone.model.instance])[0])
        alone.latch(ctx)
    curves = alone.eval(ctx, "learned_velocity_curves")
    np.testing.assert_allclose(curves[: 2 * k], 0.0, atol=1e-12)
    alone.fix(ctx, gait_phase=[1, 0.0, 1, 1])
    alone.latch(ctx)
    curves = alone.eval(ctx, "learned_velocity_curves")
    observed = np.array(seen) - 0.6  # one tick per key point, relative to the target
    if shape_only:
        observed = observed - observed.mean()
    delta = np.mean(np.abs(observed))  # the curve was 0
    expected = np.clip(observed, -delta, delta)
    if shape_only:
        expected = expected - expected.mean()
        assert abs(curves[:k].mean()) < 1e-12
    np.testing.assert_allclose(curves[:k], expected, atol=1e-9)
    np.testing.assert_allclose(curves[2 * k], cfg.k_evo_sagittal * (0.6 - np.mean(seen)), atol=1e-9)
    np.testing.assert_allclose(curves[2 * k + 2], delta, atol=1e-9)
    assert alone.eval(ctx, "recovery")[0] == 0.0
