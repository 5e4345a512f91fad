"""!JointLimits alone: zero inside every limit; past one, a one-sided spring-damper on the
coordinate, whose generalized force does the coordinate force's power (tau . v = f . qdot, with
qdot from Drake's own MapVelocityToQDot)."""

import numpy as np
import pytest

from hydrowalk.errors import ConfigError
from hydrowalk.model.joint_limits import JointLimits
from tests.blocks.harness import build_alone, pose_plant

K, C = 1000.0, 10.0


def state_of(alone, q_offsets: dict[tuple[str, int], float], v: np.ndarray | None = None) -> np.ndarray:
    ctx = pose_plant(alone, "walking", v=v)
    q = alone.plant.GetPositions(ctx)
    for (joint, c), value in q_offsets.items():
        q[alone.model.position_slice(joint).start + c] = value
    alone.plant.SetPositions(ctx, q)
    return alone.plant.GetPositionsAndVelocities(ctx)


def limit_force(alone, x: np.ndarray) -> np.ndarray:
    ctx = alone.context()
    alone.fix(ctx, state=x)
    return alone.eval(ctx, "joint_limit_generalized_force")


def test_inside_every_limit_the_force_is_exactly_zero():
    alone = build_alone(JointLimits())
    rng = np.random.default_rng(1)
    x = state_of(alone, {}, v=rng.normal(0, 2, alone.plant.num_velocities()))
    q = x[: alone.plant.num_positions()]
    for j in alone.model.spec.joints:  # the walking pose is inside the character's limits
        qj = q[alone.model.position_slice(j.name)]
        assert np.all(np.asarray(j.lower) <= qj) and np.all(qj <= np.asarray(j.upper)), j.name
    assert np.array_equal(limit_force(alone, x), np.zeros(alone.plant.num_velocities()))


@pytest.mark.parametrize("joint,coordinate,past", [("l_hip", 2, 0.3), ("l_hip", 2, -0.4), ("pelvis_torso", 1, 0.2), ("l_shoulder", 0, -0.1)])
def test_a_ball_joint_past_its_limit_gets_the_springs_force_through_the_rpy_rates(joint, coordinate, past):
    alone = build_alone(JointLimits(stiffness=K, damping=0.0))
    spec = alone.model.spec.joint(joint)
    limit = spec.upper[coordinate] if past > 0 else spec.lower[coordinate]
    x = state_of(alone, {(joint, coordinate): limit + past})
    tau = limit_force(alone, x)
    sl = alone.model.velocity_slice(joint)
    others = np.ones(tau.size, bool)
    others[sl] = False
    assert np.array_equal(tau[others], np.zeros(others.sum()))
    # Coordinate force: -K * past on the coordinate past its limit, nothing on the other two.
    f = np.zeros(3)
    f[coordinate] = -K * past
    # tau is the unique vector with tau . v = f . qdot(v) for every v: check it on each basis v.
    plant, ctx = alone.plant, alone.plant_context
    plant.SetPositionsAndVelocities(ctx, x)
    q_sl = alone.model.position_slice(joint)
    for k in range(sl.start, sl.stop):
        v = np.zeros(plant.num_velocities())
        v[k] = 1.0
        qdot = plant.MapVelocityToQDot(ctx, v)[q_sl]
        assert tau[k] == pytest.approx(f @ qdot, abs=1e-9)


def test_damping_resists_moving_further_out_and_never_pulls_back_in():
    alone = build_alone(JointLimits(stiffness=K, damping=C, stability_limit=0.0))
    spec = alone.model.spec.joint("l_ankle")  # universal: velocities are the coordinates' rates
    k = alone.model.velocity_slice("l_ankle").start
    past = 0.05
    for rate, expected in [(2.0, -K * past - C * 2.0), (-2.0, -K * past + C * 2.0), (-10.0, 0.0)]:
        v = np.zeros(alone.plant.num_velocities())
        v[k] = rate
        x = state_of(alone, {("l_ankle", 0): spec.upper[0] + past}, v=v)
        assert limit_force(alone, x)[k] == pytest.approx(expected, abs=1e-12)


def test_only_the_named_joints_are_limited_and_a_wrong_name_is_one_line():
    alone = build_alone(JointLimits(joints=["pelvis_torso"]))
    spec = alone.model.spec.joint("l_hip")
    x = state_of(alone, {("l_hip", 2): spec.upper[2] + 0.3})
    assert not limit_force(alone, x).any()
    with pytest.raises(ConfigError, match=r"blocks\.block\.joints: 'l_knee'; allowed: .*pelvis_torso"):
        build_alone(JointLimits(joints=["l_knee"]))
    with pytest.raises(ConfigError, match=r"blocks\.block\.stiffness: -1\.0"):
        build_alone(JointLimits(stiffness=-1.0))


def test_gains_are_capped_where_an_explicit_force_would_be_unstable():
    alone = build_alone(JointLimits(stiffness=K, damping=C))
    plant = alone.plant
    ctx = pose_plant(alone, "standing")
    inertia = 1.0 / np.diag(np.linalg.inv(plant.CalcMassMatrix(ctx)))
    dt = plant.time_step()

    def gains(joint: str, c: int) -> tuple[float, float]:
        """Stiffness and damping read off the output: the force at 0.01 rad past the upper limit, at rest and moving out."""
        spec, k = alone.model.spec.joint(joint), alone.model.velocity_slice(joint).start + c
        rest = limit_force(alone, state_of(alone, {(joint, c): spec.upper[c] + 0.01}))[k]
        v = np.zeros(plant.num_velocities())
        v[k] = 0.1
        moving = limit_force(alone, state_of(alone, {(joint, c): spec.upper[c] + 0.01}, v=v))[k]
        return -rest / 0.01, -(moving - rest) / 0.1

    # The ankle's second axis (0.003 kg m^2) gets less damping than asked; the back's twist the full gains.
    k_ankle, d_ankle = gains("l_ankle", 1)
    assert d_ankle < C and d_ankle * dt / inertia[alone.model.velocity_slice("l_ankle").start + 1] == pytest.approx(0.4)
    assert k_ankle == pytest.approx(K)
    assert gains("pelvis_torso", 2) == pytest.approx((K, C))


def test_a_diagram_with_a_ball_builds_and_holds_only_the_characters_joints():
    # A thrown ball adds a free body to the plant: the block reads the character's coordinates
    # inside the plant's longer state and leaves the ball's alone.
    from hydrowalk.builder import build_diagram
    from hydrowalk.environment import Environment
    from hydrowalk.pushes import Push
    from hydrowalk.scenario import load_scenario

    built = build_diagram(load_scenario("standing", ["blocks: {limits: !JointLimits {}}"]), Environment(name="dry", pushes=[Push()]))
    plant = built.plant
    assert plant.num_positions() == built.model.spec.num_joint_dofs + 7 + 7
    block = built.blocks["limits"]
    context = block.CreateDefaultContext()
    x = plant.GetPositionsAndVelocities(plant.CreateDefaultContext())
    spec = built.model.spec.joint("l_hip")
    x[built.model.position_slice("l_hip").start + 2] = spec.upper[2] + 0.1
    block.GetInputPort("state").FixValue(context, x)
    tau = block.GetOutputPort("joint_limit_generalized_force").Eval(context)
    assert tau.size == plant.num_velocities() and not tau[built.model.spec.num_joint_dofs + 6 :].any()
    assert tau[built.model.velocity_slice("l_hip").start + 2] < 0.0
