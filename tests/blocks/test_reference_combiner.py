"""!ReferenceCombiner alone, on the shipped grid: at a grid point its outputs are that gait's own
(as !SingleReference of that file gives them), between points the square-law weights by hand."""

import numpy as np
import pytest

from hydrowalk.control.reference_combiner import ReferenceCombiner
from hydrowalk.control.single_reference import SingleReference
from tests.blocks.harness import ROOT, build_alone, pose_plant, sensors_of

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
    single = build_alone(SingleReference(reference=str(ROOT / "controllers" / f"walk_v{speed}_h{height:.2f}.yaml")))
    sctx = single.context()
    single.fix(sctx, sensors=sensors, gait_phase=[0, 0.4, 1.0, 0.0])
    for port in ("reference_angles", "swing_foot_reference"):
        np.testing.assert_allclose(alone.eval(ctx, port), single.eval(sctx, port), atol=1e-12, err_msg=port)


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
