"""!GaitPhase alone: phase t / T from the start, a strike swaps stance only after min_phase, the time-out swaps anyway."""

import numpy as np
import pytest

from hydrowalk.control.gait_phase import GaitPhase
from hydrowalk.control.reference import load_reference
from hydrowalk.control.sensors import SensorLayout
from tests.blocks.harness import REFERENCE, build_alone

CONFIG = GaitPhase(min_phase=0.5, timeout_phase=1.5, strike_force=20.0, start_stance=1, start_phase=0.2)


@pytest.fixture(scope="module")
def alone():
    return build_alone(CONFIG)


def tick(alone, ctx, t: float) -> np.ndarray:
    ctx.SetTime(t)
    alone.latch(ctx)
    return alone.eval(ctx, "gait_phase")


def test_phase_counts_step_time_and_strikes_swap_after_min_phase(alone):
    T = load_reference(REFERENCE).step_time  # step_time 0: the reference's
    n = len(alone.model.body_names())
    layout = SensorLayout(n)
    sensors = np.zeros(layout.size)
    sensors[layout.foot_force] = [0.0, 600.0]  # right stance, left foot in the air
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors)
    out = tick(alone, ctx, 0.1)
    assert out[0] == 1 and out[1] == pytest.approx(0.2 + 0.1 / T, abs=1e-3) and out[3] == 0
    sensors[layout.foot_force] = [300.0, 300.0]  # the swing foot touches at phi < 0.5: no swap
    alone.fix(ctx, sensors=sensors)
    t_early = (0.45 - 0.2) * T
    assert tick(alone, ctx, t_early)[0] == 1
    t_strike = (0.55 - 0.2) * T
    out = tick(alone, ctx, t_strike)
    assert out[0] == 0 and out[1] == pytest.approx(0.0) and out[2] == 1 and out[3] == 1
    out = tick(alone, ctx, t_strike + 0.001)
    assert out[3] == 0 and out[1] == pytest.approx(0.001 / T, abs=1e-9)
    # No strike at all: the time-out at 1.5 T swaps back.
    sensors[layout.foot_force] = [600.0, 0.0]
    alone.fix(ctx, sensors=sensors)
    out = tick(alone, ctx, t_strike + 1.5 * T + 0.002)
    assert out[0] == 1 and out[2] == 2
