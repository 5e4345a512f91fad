"""!SingleReference alone: reference angles and swing-foot profile by hand from the reference file."""

import numpy as np
import pytest

from hydrowalk.control.reference import load_reference
from hydrowalk.control.single_reference import SingleReference
from tests.blocks.harness import REFERENCE, build_alone, expected_angles, hermite_catmull_rom, pose_plant, sensors_of


@pytest.fixture(scope="module")
def alone():
    return build_alone(SingleReference())


@pytest.mark.parametrize("stance", [0, 1])
@pytest.mark.parametrize("phi", [0.0, 0.13, 0.5, 0.91])
def test_angles_are_the_reference_splines_plus_balance_feedback(alone, stance, phi):
    ref = load_reference(REFERENCE)
    sk = alone.system.skeleton
    v_com = np.array([0.7, 0.12, 0.0])
    v = np.zeros(alone.plant.num_velocities())
    v[3:6] = v_com  # the floating base's translational velocity: every body moves with it
    pose_plant(alone, v=v)
    sensors = sensors_of(alone, sk)
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors, gait_phase=[stance, phi, 0.0, 0.0], target=[0.3, 0.0, 0.1], surface_height_at_root=[0.7])
    # d, v: COM minus stance foot and COM velocity, heading frame (pelvis yaw 0), coronal negated in right stance.
    com = alone.plant.CalcCenterOfMassPositionInWorld(alone.plant_context, [alone.model.instance])
    foot = alone.plant.EvalBodyPoseInWorld(alone.plant_context, alone.model.bodies[("l_foot", "r_foot")[stance]]).translation()
    sign = np.array([1.0, 1.0 if stance == 0 else -1.0])
    d = (com - foot)[:2] * sign
    np.testing.assert_allclose(alone.eval(ctx, "reference_angles"), expected_angles(ref, phi, d, v_com[:2] * sign), atol=1e-9)


def test_swing_profile_is_the_reference_lift_and_fraction_now_and_one_tick_ahead(alone):
    ref = load_reference(REFERENCE)
    pose_plant(alone)
    ctx = alone.context()
    phi = 0.37
    alone.fix(ctx, sensors=sensors_of(alone, alone.system.skeleton), gait_phase=[0, phi, 0.0, 0.0], target=[0.6, 0.0, 0.1])
    ahead = phi + 1e-3 / ref.step_time
    expected = [hermite_catmull_rom(k, p) for p in (phi, ahead) for k in (ref.swing_foot.height, ref.swing_foot.horizontal)]
    np.testing.assert_allclose(alone.eval(ctx, "swing_foot_reference"), expected, atol=1e-12)


@pytest.mark.parametrize("speed, height", [(0.1, 0.0), (0.9, 1.0)])
def test_weight_is_one_whatever_the_speed_and_the_liquid(alone, speed, height):
    pose_plant(alone)
    ctx = alone.context()
    sensors = sensors_of(alone, alone.system.skeleton)
    alone.fix(ctx, sensors=sensors, gait_phase=[0, 0.2, 1.0, 1.0], target=[speed, 0.0, 0.1], surface_height_at_root=[height])
    alone.latch(ctx)
    assert alone.eval(ctx, "reference_weights").tolist() == [1.0]
    before = alone.eval(ctx, "reference_angles")
    alone.fix(ctx, target=[0.3, 0.0, 0.1], surface_height_at_root=[0.5])
    np.testing.assert_array_equal(alone.eval(ctx, "reference_angles"), before)
