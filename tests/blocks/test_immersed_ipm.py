"""!ImmersedIpm alone: the user's placement while the COM rises, the IPM's once it falls or in a
recovery step (closed forms), and Delta_s <- clip(Delta_s + beta (V - V_d)) at each step end."""

import numpy as np
import pytest

from hydrowalk.control.immersed_ipm import ImmersedIpm
from hydrowalk.control.skeleton import GRAVITY
from tests.blocks.harness import build_alone, pose_plant, sensors_of

WIDE = dict(sagittal_limits=[-2.0, 2.0], coronal_limits=[-2.0, 2.0], alpha=0.15, alpha_coronal=0.1, handover=0.0)


def ipm(v, h):
    v = np.asarray(v, float)
    return v * np.sqrt(h / GRAVITY + v * v / (4 * GRAVITY**2))


def moving(alone, com_velocity):
    v = np.zeros(alone.plant.num_velocities())
    v[3:6] = com_velocity
    pose_plant(alone, v=v)
    return sensors_of(alone, alone.system.skeleton)


def expected_placement(alone, stance, target, velocity_xy):
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    com = plant.CalcCenterOfMassPositionInWorld(pc, [model.instance])
    foot = plant.EvalBodyPoseInWorld(pc, model.bodies[("l_foot", "r_foot")[stance]]).translation()
    d = ipm(velocity_xy, com[2] - foot[2])
    outward = -1.0 if stance == 0 else 1.0
    return com[:2] + np.array([d[0] - WIDE["alpha"] * target[0], d[1] - WIDE["alpha_coronal"] * target[1] + outward * 0.5 * target[2]])


@pytest.mark.parametrize("stance", [0, 1])
def test_rising_uses_the_target_velocity_and_falling_the_measured_one(stance):
    alone = build_alone(ImmersedIpm(**WIDE, rising_velocity="target"))
    target = np.array([0.6, 0.05, 0.12])
    full = [0.05, 1.0, 0.05, 1.0]  # s = 1: the target is the placement itself
    for vz, falling in ((0.1, False), (-0.1, True)):
        sensors = moving(alone, [0.9, -0.1, vz])
        ctx = alone.context()
        alone.fix(ctx, sensors=sensors, gait_phase=[stance, 0.0, 1, 1], target=target, swing_foot_reference=full)
        alone.latch(ctx)
        alone.fix(ctx, gait_phase=[stance, 0.5, 1, 0])
        alone.latch(ctx)
        out = alone.eval(ctx, "swing_foot_target")
        state = alone.eval(ctx, "foot_placement_state")
        assert state[0] == (1.0 if falling else 0.0)
        velocity = [0.9, -0.1] if falling else target[:2]
        np.testing.assert_allclose(out[:2], expected_placement(alone, stance, target, velocity), atol=1e-9)


def test_a_recovery_step_uses_the_ipm_while_rising():
    alone = build_alone(ImmersedIpm(**WIDE, rising_velocity="target"))
    target = np.array([0.6, 0.0, 0.12])
    sensors = moving(alone, [0.3, 0.0, 0.2])
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors, gait_phase=[0, 0.3, 1, 0], target=target, swing_foot_reference=[0.05, 1.0, 0.05, 1.0], recovery=[1.0])
    np.testing.assert_allclose(alone.eval(ctx, "swing_foot_target")[:2], expected_placement(alone, 0, target, [0.3, 0.0]), atol=1e-9)
    assert alone.eval(ctx, "foot_placement_state")[0] == 1.0


@pytest.mark.parametrize("speed, expected", [(0.8, 0.1 * (0.8 - 0.6)), (3.0, 0.09)])
def test_step_offset_learns_beta_times_the_speed_error_and_is_bounded(speed, expected):
    alone = build_alone(ImmersedIpm(beta=0.1, max_offset=0.09))
    sensors = moving(alone, [speed, 0.0, 0.0])
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors, gait_phase=[0, 0.0, 1, 1], target=[0.6, 0.0, 0.1])
    alone.latch(ctx)
    for phi in np.linspace(0.01, 0.99, 20):
        alone.fix(ctx, gait_phase=[0, phi, 1, 0])
        alone.latch(ctx)
    np.testing.assert_array_equal(alone.eval(ctx, "foot_placement_state")[1:], 0.0)
    alone.fix(ctx, gait_phase=[1, 0.0, 2, 1])
    alone.latch(ctx)
    np.testing.assert_allclose(alone.eval(ctx, "foot_placement_state")[1:], [expected, 0.0], atol=1e-12)


def _step(alone, ctx, stance: int, index: int, targets: list[float]) -> None:
    """One step of len(targets) ticks at those sagittal targets, then the next step's strike."""
    for phi, target in zip(np.linspace(0.01, 0.99, len(targets)), targets, strict=True):
        alone.fix(ctx, gait_phase=[stance, phi, index, 0], target=[target, 0.0, 0.1])
        alone.latch(ctx)
    alone.fix(ctx, gait_phase=[1 - stance, 0.0, index + 1, 1])
    alone.latch(ctx)


@pytest.mark.parametrize("hold", [0, 1, 2, 3])
def test_step_offset_is_held_for_the_steps_after_a_target_change(hold):
    """V = 0.5 m/s throughout; the target is 0.6, changes to 0.3 halfway through step 1 and stays.
    Step ends 1 .. hold leave Delta_s alone; every other adds beta (V - the target at the step end)."""
    alone = build_alone(ImmersedIpm(beta=0.1, max_offset=0.09, offset_hold_steps=hold))
    sensors = moving(alone, [0.5, 0.0, 0.0])
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors, gait_phase=[0, 0.0, 0, 1], target=[0.6, 0.0, 0.1])
    alone.latch(ctx)
    _step(alone, ctx, 0, 0, [0.6] * 20)
    expected = 0.1 * (0.5 - 0.6)
    np.testing.assert_allclose(alone.eval(ctx, "foot_placement_state")[1], expected, atol=1e-12)
    _step(alone, ctx, 1, 1, [0.6] * 10 + [0.3] * 10)
    for k in range(1, 5):
        if k > 1:
            _step(alone, ctx, k % 2, k, [0.3] * 20)
        if k > hold:
            expected += 0.1 * (0.5 - 0.3)
        np.testing.assert_allclose(alone.eval(ctx, "foot_placement_state")[1], expected, atol=1e-12)


def test_a_negative_hold_is_refused():
    from hydrowalk.errors import ConfigError

    with pytest.raises(ConfigError, match="offset_hold_steps"):
        build_alone(ImmersedIpm(offset_hold_steps=-1))
