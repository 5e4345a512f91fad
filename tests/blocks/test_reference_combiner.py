"""!ReferenceCombiner alone, on the shipped grid: at a grid point its outputs are that gait's own
(its splines and feedback evaluated by hand), between points the square-law weights by hand."""

import numpy as np
import pytest

from hydrowalk.control.reference import load_reference
from hydrowalk.control.reference_combiner import ReferenceCombiner
from hydrowalk.control.reference_set import load_variant, merge_variant
from tests.blocks.harness import REFERENCE, ROOT, build_alone, expected_angles, hermite_catmull_rom, pose_plant, sensors_of

SPEEDS = (0.3, 0.7)
HEIGHTS = (0.0, 0.25, 0.5, 0.75, 1.0)


@pytest.fixture(scope="module")
def alone():
    return build_alone(ReferenceCombiner(directory=str(ROOT / "controllers")))


def evaluate(alone, sensors, speed, height, phase=(0, 0.4)):
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors, gait_phase=[*phase, 1.0, 1.0], target=[speed, 0.0, 0.1], surface_height_at_root=[height])
    alone.latch(ctx)  # the weights are taken at step events
    alone.fix(ctx, gait_phase=[*phase, 1.0, 0.0])
    return ctx


@pytest.mark.parametrize("speed, height", [(0.3, 0.0), (0.7, 0.5), (0.3, 1.0)])
def test_at_a_grid_point_the_outputs_are_that_gaits_own(alone, speed, height):
    pose_plant(alone)
    sensors = sensors_of(alone, alone.system.skeleton)
    ctx = evaluate(alone, sensors, speed, height)
    weights = alone.eval(ctx, "reference_weights").reshape(len(SPEEDS), len(HEIGHTS))
    assert weights[SPEEDS.index(speed), HEIGHTS.index(height)] == pytest.approx(1.0) and weights.sum() == pytest.approx(1.0)
    # That gait: the standard reference with the variant's roles and swing foot, evaluated by hand.
    gait = merge_variant(load_reference(REFERENCE), load_variant(ROOT / "controllers" / f"walk_v{speed}_h{height:.2f}.yaml"), "test")
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    com = plant.CalcCenterOfMassPositionInWorld(pc, [model.instance])
    d = (com - plant.EvalBodyPoseInWorld(pc, model.bodies["l_foot"]).translation())[:2]
    np.testing.assert_allclose(alone.eval(ctx, "reference_angles"), expected_angles(gait, 0.4, d, np.zeros(2)), atol=1e-9)
    ahead = 0.4 + 1e-3 / gait.step_time
    swing = [hermite_catmull_rom(k, p) for p in (0.4, ahead) for k in (gait.swing_foot.height, gait.swing_foot.horizontal)]
    np.testing.assert_allclose(alone.eval(ctx, "swing_foot_reference"), swing, atol=1e-12)


def test_between_grid_points_the_weights_follow_the_square_law(alone):
    pose_plant(alone)
    sensors = sensors_of(alone, alone.system.skeleton)
    speed, height = 0.4, 0.6
    rv, rh = ((speed - 0.3) / 0.4) ** 2, ((height - 0.5) / 0.25) ** 2
    ctx = evaluate(alone, sensors, speed, height)
    w = alone.eval(ctx, "reference_weights").reshape(len(SPEEDS), len(HEIGHTS))
    expected = np.zeros_like(w)
    expected[0, 2], expected[1, 2] = (1 - rv) * (1 - rh), rv * (1 - rh)
    expected[0, 3], expected[1, 3] = (1 - rv) * rh, rv * rh
    np.testing.assert_allclose(w, expected, atol=1e-12)
    # The weights hold between step events whatever the target does.
    alone.fix(ctx, target=[0.7, 0.0, 0.1], surface_height_at_root=[0.0])
    np.testing.assert_allclose(alone.eval(ctx, "reference_weights").reshape(w.shape), expected, atol=1e-12)
