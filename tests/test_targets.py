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


def test_walk_in_holds_its_speed_then_ramps_to_the_runs_targets_and_follows_the_schedule():
    from hydrowalk.scenario import Scenario, Start
    from hydrowalk.targets import commanded_target

    run = Target(sagittal_speed=0.2, coronal_speed=-0.1, schedule=[TargetChange(time=30.0, sagittal_speed=0.8)])
    scenario = Scenario(target=run, start=Start(approach_speed=0.6, approach_time=5.0, approach_rate=0.25))
    t = commanded_target(scenario)
    np.testing.assert_allclose(target_at(t, 0.0)[:2], [0.6, 0.0])
    np.testing.assert_allclose(target_at(t, 4.99)[:2], [0.6, 0.0])
    # 0.25 m/s per s from 5 s: 0.4 m/s down takes 1.6 s, 0.1 m/s sideways 0.4 s.
    np.testing.assert_allclose(target_at(t, 5.8)[:2], [0.6 - 0.2, -0.1])
    np.testing.assert_allclose(target_at(t, 5.2)[:2], [0.55, -0.05])
    np.testing.assert_allclose(target_at(t, 6.6)[:2], [0.2, -0.1])
    # The run's own schedule still jumps once the walk-in has caught up.
    np.testing.assert_allclose(target_at(t, 29.99)[:2], [0.2, -0.1])
    np.testing.assert_allclose(target_at(t, 30.0)[:2], [0.8, -0.1])
    # A walk-in at the run's own first speeds is no walk-in at all.
    same = Scenario(target=Target(sagittal_speed=0.6), start=Start(approach_speed=0.6))
    assert commanded_target(same) is same.target


def test_a_user_speed_on_paper_yaml_commands_what_the_speeds_acceptance_cells_command():
    """`hydrowalk run paper --speed v` walks in like tools/acceptance.py's speed cells (start at
    0.6 m/s, ramp at 0.25 m/s per s from 5 s), so those 60 s cells are that command's runs."""
    from hydrowalk.scenario import load_scenario
    from hydrowalk.targets import commanded_target

    times = np.arange(0.0, 60.0, 0.01)
    for v in (0.2, 0.8):
        user = load_scenario("paper", [f"target: {{sagittal_speed: {v}}}"])
        cell = load_scenario("paper", [f"target: {{sagittal_speed: 0.6, coronal_speed: 0.0, max_speed_rate: 0.25, schedule: [{{time: 5.0, sagittal_speed: {v}, coronal_speed: 0.0}}]}}"])
        a, b = commanded_target(user), commanded_target(cell)
        np.testing.assert_allclose([target_at(a, x) for x in times], [target_at(b, x) for x in times], atol=1e-12)
