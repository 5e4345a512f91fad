"""!StandingPd alone: joint PD towards the pose, by hand for a hinge and a ball joint, clamped to the effort limits."""

import numpy as np
import pytest
from pydrake.math import RollPitchYaw, RotationMatrix

from hydrowalk.control.standing_pd import DEFAULT_GAINS, StandingPd
from hydrowalk.model.poses import pose_positions
from tests.blocks.harness import build_alone


@pytest.fixture(scope="module")
def alone():
    return build_alone(StandingPd(stability_limit=0.0))


def torque(alone, q, v):
    ctx = alone.context()
    alone.fix(ctx, state=np.concatenate([q, v]))
    return alone.eval(ctx, "applied_generalized_force")


def test_no_torque_in_the_pose_and_the_hand_pd_law_off_it(alone):
    plant, model = alone.plant, alone.model
    q0 = pose_positions(plant, model, "standing")
    nv = plant.num_velocities()
    np.testing.assert_allclose(torque(alone, q0, np.zeros(nv)), 0.0, atol=1e-9)
    # Knee (hinge): tau = kp (q* - q) - kd v on that coordinate only.
    kp, kd = DEFAULT_GAINS["knee"]
    iq, iv = model.position_slice("l_knee").start, model.velocity_slice("l_knee").start
    q, v = q0.copy(), np.zeros(nv)
    q[iq] += 0.02
    v[iv] = -0.3
    tau = torque(alone, q, v)
    assert tau[iv] == pytest.approx(-kp * 0.02 + kd * 0.3, rel=1e-12)
    assert np.count_nonzero(np.abs(tau) > 1e-9) == 1
    # Hip (ball, rpy coordinates): the pose turned by eps about the joint frame's x gets -kp eps about x.
    kp, kd = DEFAULT_GAINS["hip"]
    qs, vs = model.position_slice("r_hip"), model.velocity_slice("r_hip")
    R_target = RotationMatrix(RollPitchYaw(q0[qs]))
    eps = 0.01
    q = q0.copy()
    q[qs] = RollPitchYaw(RotationMatrix.MakeXRotation(eps) @ R_target).vector()
    tau = torque(alone, q, np.zeros(nv))
    np.testing.assert_allclose(tau[vs], [-kp * eps, 0.0, 0.0], atol=1e-9)
    # The floating base is never actuated.
    np.testing.assert_array_equal(tau[:6], 0.0)


def test_torques_are_clamped_to_the_characters_effort_limits(alone):
    plant, model = alone.plant, alone.model
    q = pose_positions(plant, model, "standing")
    rng = np.random.default_rng(3)
    q[7:] += rng.uniform(-1.0, 1.0, q.size - 7)
    tau = torque(alone, q, rng.normal(0, 20, plant.num_velocities()))
    for spec in model.spec.joints:
        part = tau[model.velocity_slice(spec.name)]
        assert np.all(np.abs(part) <= spec.effort_limit + 1e-12), spec.name
    saturated = [np.any(np.isclose(np.abs(tau[model.velocity_slice(s.name)]), s.effort_limit)) for s in model.spec.joints]
    assert any(saturated)


def test_the_stability_cap_only_lowers_gains(alone):
    capped = build_alone(StandingPd())
    plant, model = capped.plant, capped.model
    q0 = pose_positions(plant, model, "standing")
    v = np.zeros(plant.num_velocities())
    iq, iv = model.position_slice("l_toe").start, model.velocity_slice("l_toe").start
    q = q0.copy()
    q[iq] += 0.01
    free = torque(alone, q, v)[iv]
    held = torque(capped, q, v)[iv]
    assert free == pytest.approx(-DEFAULT_GAINS["toe"][0] * 0.01)
    assert 0 < held / free <= 1.0
