"""Step-averaged speeds and schedule settling on synthetic logs, against hand counts."""

import numpy as np
import pytest

from hydrowalk.metrics import compute_metrics, liquid_settling, schedule_settling, step_mean_speeds, steps_to_settle, steps_to_within
from hydrowalk.scenario import Target, TargetChange
from hydrowalk.targets import target_at

DT = 0.01
STEP = 0.5


def synthetic_logs(duration: float, sagittal, heading: float = 0.0, target: Target | None = None) -> dict[str, np.ndarray]:
    """Logs of a walk with 0.5 s steps whose character-frame sagittal speed is ``sagittal(t)``."""
    t = np.arange(0.0, duration, DT)
    v = np.array([sagittal(x) for x in t])
    c, s = np.cos(heading), np.sin(heading)
    com_velocity = np.stack([c * v, s * v, np.zeros_like(v)], axis=1)
    gait = np.zeros((t.size, 4))
    gait[:, 2] = np.floor(t / STEP + 1e-9)
    logs = {"time": t, "com_velocity": com_velocity, "heading": np.full(t.size, heading), "gait_phase": gait}
    if target is not None:
        logs["target"] = np.array([target_at(target, x) for x in t])
    return logs


def test_step_mean_speeds_average_each_step_in_the_character_frame():
    heading = 1.1  # walking north-west: the world velocity is rotated, the character-frame speed is not
    logs = synthetic_logs(3.0, lambda t: 0.2 + 0.1 * np.floor(t / STEP), heading)
    starts, means, targets = step_mean_speeds(logs)
    np.testing.assert_allclose(starts, np.arange(6) * STEP, atol=1e-12)
    np.testing.assert_allclose(means, 0.2 + 0.1 * np.arange(6), atol=1e-12)
    np.testing.assert_array_equal(targets, np.zeros(6))  # no target logged


def test_step_mean_speeds_without_a_gait_phase_is_empty():
    logs = synthetic_logs(1.0, lambda t: 0.5)
    del logs["gait_phase"]
    assert all(a.size == 0 for a in step_mean_speeds(logs))


def test_an_overshoot_counts_for_within_but_not_for_settled():
    starts = np.arange(10) * STEP
    means = np.array([0.30, 0.80, 0.87, 0.97, 0.96, 0.91, 0.90, 0.90, 0.90, 0.90])
    goal = np.full(10, 0.9)
    # change at 0.2 s: the step starting at 0 contains it, so step 1 is the one starting at 0.5 s
    assert steps_to_within(0.2, starts, means, goal) == 2  # 0.87
    assert steps_to_settle(0.2, starts, means, goal) == 5  # 0.91 and the four after it; 0.97 and 0.96 break the run
    assert steps_to_settle(0.2, starts, means, goal, hold=6) is None  # only five in a row before the run ends
    assert steps_to_within(0.2, starts, means, goal, tol=0.005) == 6
    assert steps_to_within(0.2, starts, np.full(10, 0.3), goal) is None


def test_schedule_settling_counts_against_the_scheduled_speed_not_the_ramp():
    target = Target(sagittal_speed=0.3, max_speed_rate=0.25, schedule=[TargetChange(time=2.0, sagittal_speed=0.9)])
    # a walk that follows the ramped command (0.3 m/s at 2 s to 0.9 m/s at 4.4 s) exactly
    logs = synthetic_logs(8.0, lambda t: target_at(target, t)[0], target=target)
    [record] = schedule_settling(logs, target)
    # the steps after the switch start at 2.5, 3.0, 3.5 and 4.0 s; their means are 0.486, 0.611 and
    # 0.736 (the ramp at the step's middle), then (41 x 0.85 + 9 x 0.9) / 50 = 0.859 with the ramp
    # ending at 4.4 s: the first within 0.05 of 0.9, and every later step is 0.9
    assert record == {"time": 2.0, "sagittal_speed": 0.9, "steps_to_within": 4, "steps_to_settle": 4}
    _, means, logged = step_mean_speeds(logs)
    np.testing.assert_allclose(means[5:9], [0.48625, 0.61125, 0.73625, 0.859], atol=1e-9)
    assert logged[8] == pytest.approx(0.859)  # the logged target is the ramped command the step saw


def test_schedule_settling_skips_changes_after_the_run_and_is_in_compute_metrics():
    target = Target(sagittal_speed=0.6, schedule=[TargetChange(time=1.0, sagittal_speed=0.7), TargetChange(time=99.0, sagittal_speed=0.3)])
    logs = synthetic_logs(5.0, lambda t: 0.6 if t < 1.5 else 0.7)
    metrics = compute_metrics(logs, target, DT)
    assert metrics["schedule_settling"] == [{"time": 1.0, "sagittal_speed": 0.7, "steps_to_within": 1, "steps_to_settle": 1}]


def test_liquid_settling_counts_steps_after_each_liquid_change_inside_the_run():
    # 0.6 m/s target; the speed sags to 0.4 for the two steps after 3.1 s, then comes back.
    target = Target(sagittal_speed=0.6)
    logs = synthetic_logs(6.0, lambda t: 0.4 if 3.5 <= t < 4.5 else 0.6, target=target)
    [row] = liquid_settling(logs, [3.1, 9.0])  # 9 s is after the run: left out
    # the step starting at 3.0 holds the change; steps 1-2 (3.5, 4.0) are off, step 3 (4.5) is back
    assert row == {"time": 3.1, "steps_to_within": 3, "steps_to_settle": None}  # only 3 steps remain after 4.5 s
    assert liquid_settling(logs, []) == []
