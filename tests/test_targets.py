"""TargetSource's schedule: jumps by default, ramps at max_speed_rate (closed-form checks)."""

import numpy as np
import pytest

from hydrowalk.scenario import Target, TargetChange
from hydrowalk.targets import target_at


def schedule(rate: float) -> Target:
    return Target(
        sagittal_speed=0.3,
        coronal_speed=0.0,
        step_width=0.1,
        schedule=[
            TargetChange(time=20.0, sagittal_speed=0.9, step_width=0.12),
            TargetChange(time=40.0, sagittal_speed=0.5, coronal_speed=0.1),
        ],
        max_speed_rate=rate,
    )


def test_without_a_rate_the_schedule_jumps():
    t = schedule(0.0)
    np.testing.assert_allclose(target_at(t, 19.99), [0.3, 0.0, 0.1])
    np.testing.assert_allclose(target_at(t, 20.0), [0.9, 0.0, 0.12])
    np.testing.assert_allclose(target_at(t, 45.0), [0.5, 0.1, 0.12])


@pytest.mark.parametrize(
    ("time", "expected"), [(20.0, 0.3), (21.0, 0.6), (22.0, 0.9), (39.0, 0.9), (40.5, 0.75), (41.0, 0.6), (42.0, 0.5), (50.0, 0.5)]
)
def test_with_a_rate_the_speeds_ramp_and_the_width_jumps(time, expected):
    value = target_at(schedule(0.3), time)
    assert value[0] == pytest.approx(expected)
    assert value[2] == pytest.approx(0.12 if time >= 20.0 else 0.1)
    assert value[1] == pytest.approx(min(max(time - 40.0, 0.0) * 0.3, 0.1))


def test_a_change_during_a_ramp_starts_from_where_the_ramp_is():
    t = Target(
        sagittal_speed=0.3,
        schedule=[TargetChange(time=20.0, sagittal_speed=0.9), TargetChange(time=21.0, sagittal_speed=0.5)],
        max_speed_rate=0.3,
    )
    assert target_at(t, 21.0)[0] == pytest.approx(0.6)
    assert target_at(t, 21.2)[0] == pytest.approx(0.54)
    assert target_at(t, 22.0)[0] == pytest.approx(0.5)
