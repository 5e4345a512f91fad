"""!WeightShiftStart alone: no torque in the standing pose at t = 0, full weight during the shift
and hold, a linear hand-over over blend_time, nothing after."""

import numpy as np
import pytest

from hydrowalk.control.weight_shift_start import WeightShiftStart
from hydrowalk.model.poses import pose_positions
from tests.blocks.harness import build_alone

CONFIG = WeightShiftStart(shift_time=0.5, hold_time=0.2, blend_time=0.1)


@pytest.fixture(scope="module")
def alone():
    return build_alone(CONFIG)


def test_standing_still_at_t0_needs_no_torque_and_the_weight_hands_over_linearly(alone):
    plant, model = alone.plant, alone.model
    ctx = alone.context()
    q = pose_positions(plant, model, "standing")
    alone.fix(ctx, state=np.concatenate([q, np.zeros(plant.num_velocities())]), gait_phase=[0, 0.0, 0, 0])
    np.testing.assert_allclose(alone.eval(ctx, "start_torque"), 0.0, atol=1e-9)
    for t, w in ((0.0, 1.0), (0.3, 1.0), (0.69, 1.0), (0.75, 0.5), (0.78, 0.2), (0.8, 0.0), (5.0, 0.0)):
        ctx.SetTime(t)
        assert alone.eval(ctx, "start_weight")[0] == pytest.approx(w, abs=1e-9), t
    ctx.SetTime(5.0)
    np.testing.assert_array_equal(alone.eval(ctx, "start_torque"), 0.0)


def test_mid_shift_the_torque_pulls_towards_the_shifted_pose(alone):
    """Half-way through the shift, the standing pose is behind the target: the torque is not zero,
    and it points along the way the shift goes (it does positive work moving the joints there)."""
    plant, model = alone.plant, alone.model
    ctx = alone.context()
    q = pose_positions(plant, model, "standing")
    alone.fix(ctx, state=np.concatenate([q, np.zeros(plant.num_velocities())]), gait_phase=[0, 0.0, 0, 0])
    ctx.SetTime(0.25)
    mid = alone.eval(ctx, "start_torque")
    ctx.SetTime(0.5)
    full = alone.eval(ctx, "start_torque")
    assert np.linalg.norm(mid) > 1.0 and mid @ full > 0
    # The pull grows with the ramp.
    assert np.linalg.norm(mid) < np.linalg.norm(full)
