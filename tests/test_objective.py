"""Eq. (2) terms against hand computations; graded penalties order failures sensibly."""

import numpy as np
import pytest

from hydrowalk.optimize.objective import (
    ObjectiveWeights,
    acceleration_cost,
    drag_torque_norms,
    joint_torque_norms,
    motion_cost,
    penalty,
)

SLICES = [slice(0, 3), slice(3, 4)]  # a ball joint then a hinge


def test_energy_term_is_the_sum_of_joint_torque_norms():
    tau = np.array([[3.0, 4.0, 0.0, -2.0], [0.0, 0.0, 0.0, 1.0]])
    assert joint_torque_norms(tau, SLICES).tolist() == [5.0 + 2.0, 0.0 + 1.0]


def test_drag_term_sums_per_body_torque_norms():
    torques = np.array([[1.0, 2.0, 2.0, 0.0, 0.0, -4.0]])  # two bodies: |(1,2,2)| = 3, |(0,0,-4)| = 4
    assert drag_torque_norms(torques).tolist() == [7.0]


def test_acceleration_term_weights_desired_a_quarter_and_actual_three_quarters():
    qdd = np.array([[1.0, 0.0, 0.0, 2.0]])
    qdd_d = np.array([[0.0, 2.0, 0.0, 0.0]])
    masses = np.array([6.6, 3.2])
    expected = 6.6 * (0.25 * 4.0 + 0.75 * 1.0) + 3.2 * (0.25 * 0.0 + 0.75 * 4.0)
    assert acceleration_cost(qdd, qdd_d, SLICES, masses)[0] == pytest.approx(expected)


def test_motion_cost_by_hand():
    e, d, a = np.array([1.0, 2.0]), np.array([0.5, 0.0]), np.array([0.0, 4.0])
    offset = np.array([[0.09, 0.0], [0.0, 0.0]])  # R_ipm_alt = 1 then 0
    w = ObjectiveWeights(3.0, 6.0, 1.0)
    expected = ((3 * 1 + 6 * 0.5 + 0) * 1.1 + (3 * 2 + 0 + 4) * 1.0) * 0.01
    assert motion_cost(0.01, w, e, d, a, offset) == pytest.approx(expected)
    heavier = ((3 * 1 + 6 * 0.5 + 0) * 2.0 + (3 * 2 + 0 + 4) * 1.0) * 0.01  # w = 1: (1 + 1 * 1) then (1 + 0)
    assert motion_cost(0.01, w, e, d, a, offset, ipm_offset_weight=1.0) == pytest.approx(heavier)
    assert motion_cost(0.01, w, e, d, a, offset, ipm_offset_weight=0.0) == pytest.approx((6 + 10) * 0.01)


def test_penalties_rank_failures_from_worst_to_best():
    T = 10.0
    early_fall = penalty(True, 1.0, T, 0, 0.0, 0.6)
    late_fall = penalty(True, 9.0, T, 0, 0.0, 0.6)
    many_recoveries = penalty(False, None, T, 5, 0.0, 0.6)
    one_recovery = penalty(False, None, T, 1, 0.0, 0.6)
    big_speed_miss = penalty(False, None, T, 0, 0.3, 0.6)
    small_speed_miss = penalty(False, None, T, 0, 0.01, 0.6)
    fine = penalty(False, None, T, 0, 0.005, 0.6)
    ranking = [early_fall, late_fall, many_recoveries, one_recovery, big_speed_miss, small_speed_miss, fine]
    assert ranking == sorted(ranking, reverse=True)
    assert fine == 0.0
    # Tiers keep the paper's order: any fall > any recovery > any speed miss > any motion cost here.
    assert late_fall > penalty(False, None, T, 100, 10.0, 0.6)
    assert penalty(False, None, T, 1, 0.0, 0.6) > penalty(False, None, T, 0, 100.0, 0.6)


def test_evaluation_window_opens_at_the_tenth_strike_or_the_time_out():
    from hydrowalk.optimize.gait_problem import evaluation_window

    t = np.arange(0.0, 20.0, 0.01)
    steps = np.floor(t / 0.6)
    gait = np.stack([steps % 2, np.zeros_like(t), steps, np.zeros_like(t)], axis=1)
    assert evaluation_window(t, gait, 10, 12.0) == pytest.approx(6.0)
    assert evaluation_window(t, gait, 30, 12.0) == 12.0
    assert evaluation_window(t, None, 10, 12.0) == 12.0
