"""!TorqueLimiter alone: the sum of its inputs clamped to the character file's effort limits, the
start torque blended in by its weight, and the latched output one period behind."""

import numpy as np
import pytest

from hydrowalk.control.torque_limiter import TorqueLimiter
from tests.blocks.harness import build_alone


def limits_from_the_character(alone) -> np.ndarray:
    out = np.zeros(alone.plant.num_velocities())
    for spec in alone.model.spec.joints:
        out[alone.model.velocity_slice(spec.name)] = spec.effort_limit
    return out


def test_sum_is_clamped_per_coordinate_and_the_base_gets_nothing():
    alone = build_alone(TorqueLimiter(period=0.0))
    nv = alone.plant.num_velocities()
    rng = np.random.default_rng(0)
    pd, comp, vel = rng.normal(0, 150, (3, nv))
    ctx = alone.context()
    alone.fix(ctx, pd_torque=pd, compensation_torque=comp, velocity_torque=vel)
    limits = limits_from_the_character(alone)
    expected = np.clip(pd + comp + vel, -limits, limits)
    np.testing.assert_allclose(alone.eval(ctx, "applied_generalized_force"), expected, atol=1e-12)
    np.testing.assert_array_equal(alone.eval(ctx, "saturation"), (np.abs(pd + comp + vel) >= limits).astype(float) * (limits > 0))
    # The start block's torque replaces the walk's in proportion to its weight.
    start = rng.normal(0, 20, nv)
    alone.fix(ctx, start_torque=start, start_weight=[0.25])
    np.testing.assert_allclose(
        alone.eval(ctx, "applied_generalized_force"), np.clip(0.75 * (pd + comp + vel) + 0.25 * start, -limits, limits), atol=1e-12
    )


def test_latched_output_holds_the_last_update():
    alone = build_alone(TorqueLimiter(period=1e-3))
    nv = alone.plant.num_velocities()
    ctx = alone.context()
    alone.fix(ctx, pd_torque=np.full(nv, 10.0))
    np.testing.assert_array_equal(alone.eval(ctx, "applied_generalized_force"), 0.0)  # nothing latched yet
    alone.latch(ctx)
    out = alone.eval(ctx, "applied_generalized_force")
    assert out[:6].tolist() == [0.0] * 6 and out[6:] == pytest.approx(np.full(nv - 6, 10.0))
    alone.fix(ctx, pd_torque=np.full(nv, -5.0))
    assert alone.eval(ctx, "applied_generalized_force")[6] == 10.0
