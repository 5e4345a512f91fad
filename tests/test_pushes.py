"""Projectile balls: they hit the aimed body at the predicted time; push metrics on synthetic logs."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from hydrowalk.builder import build_diagram
from hydrowalk.environment import Environment
from hydrowalk.errors import ConfigError
from hydrowalk.metrics import push_metrics
from hydrowalk.model.poses import set_start_state
from hydrowalk.pushes import Push, launch, park_balls
from hydrowalk.scenario import Target, load_scenario


# (A ball from the side at torso height meets the hanging arm first, so sideways shots aim at the head.)
@pytest.mark.parametrize("direction,target,half_width", [("left", "head", 0.105), ("front", "torso", 0.135), ("back", "torso", 0.135)])
def test_ball_hits_the_target_body_when_predicted(direction, target, half_width):
    push = Push(time=0.2, mass=5.0, radius=0.1, speed=5.4, direction=direction, target=target)
    built = build_diagram(load_scenario("standing", ["start: {joint_noise: 0}"]), Environment(name="dry", pushes=[push]))
    plant = built.plant
    sim = Simulator(built.diagram)
    ctx = sim.get_mutable_context()
    pc = plant.GetMyMutableContextFromRoot(ctx)
    set_start_state(plant, pc, built.model, "standing")
    park_balls(plant, pc, built.balls)
    sim.AdvanceTo(push.time)
    record = launch(plant, pc, built.balls[0], built.model.bodies[target], 0.0)
    ball, torso = built.balls[0].body.index(), built.model.bodies[target].index()
    first_contact = None
    while ctx.get_time() < push.time + 0.5 and first_contact is None:
        sim.AdvanceTo(ctx.get_time() + 1e-3)
        contacts = plant.get_contact_results_output_port().Eval(pc)
        for i in range(contacts.num_point_pair_contacts()):
            info = contacts.point_pair_contact_info(i)
            if {info.bodyA_index(), info.bodyB_index()} == {ball, torso}:
                first_contact = ctx.get_time()
    # Surfaces meet (ball radius + torso half-width along the path) before the centres would.
    expected = record["predicted_arrival"] - (push.radius + half_width) / push.speed
    assert first_contact is not None, f"the ball missed the {target}"
    assert first_contact == pytest.approx(expected, abs=0.01)


def test_push_metrics_on_a_synthetic_log():
    t = np.arange(0.0, 10.0, 0.01)
    v = np.zeros((t.size, 3))
    v[:, 0] = 0.6
    hit = (t >= 5.0) & (t < 7.0)
    v[hit, 0] = 0.6 - 0.4 * np.exp(-(t[hit] - 5.0) * 2.0)  # knocked back by 0.4 m/s, decays
    logs = {"time": t, "com_velocity": v, "heading": np.zeros(t.size)}
    steps = np.floor(t / 0.5)  # a step every 0.5 s
    logs["gait_phase"] = np.stack([steps % 2, (t % 0.5) / 0.5, steps, np.zeros(t.size)], axis=1)
    out = push_metrics(logs, Target(sagittal_speed=0.6), [{"time": 4.9, "speed": 5.4, "direction": "front", "predicted_arrival": 5.0}])
    assert out["max_speed_deviation_after_push"] == pytest.approx(0.4, abs=1e-9)
    # Step means of 0.4 e^{-2s}: step k covers [0.5k, 0.5k + 0.5); the first mean <= 0.05 is k = 2
    # (mean of 0.4 e^{-2s} over [1, 1.5) = 0.4 (e^-2 - e^-3) / 1 = 0.034).
    assert out["steps_to_recover"] == 2
    assert 0.5 < out["time_to_recover"] < 1.6


def test_the_gaits_own_sway_is_not_a_deviation_from_the_target():
    """A walk on its target sways within each step (sideways 0.1 m/s, fore-aft 0.05 m/s, zero on
    every step's average): the mean of |v - v_d| is then about 0.07 m/s, yet the walk is on target.
    Recovery is judged on the averaged velocity, so the knock-back's decay alone decides it."""
    t = np.arange(0.0, 10.0, 0.01)
    phase = 2.0 * np.pi * (t % 0.5) / 0.5
    v = np.zeros((t.size, 3))
    v[:, 0] = 0.6 + 0.05 * np.cos(2.0 * phase)
    v[:, 1] = 0.1 * np.sin(phase)
    hit = (t >= 5.0) & (t < 7.0)
    v[hit, 0] -= 0.4 * np.exp(-(t[hit] - 5.0) * 2.0)
    logs = {"time": t, "com_velocity": v, "heading": np.zeros(t.size)}
    steps = np.floor(t / 0.5)
    logs["gait_phase"] = np.stack([steps % 2, (t % 0.5) / 0.5, steps, np.zeros(t.size)], axis=1)
    before = t < 5.0
    assert np.mean(np.hypot(v[before, 0] - 0.6, v[before, 1])) > 0.05  # the sway alone
    out = push_metrics(logs, Target(sagittal_speed=0.6), [{"time": 4.9, "speed": 5.4, "direction": "front", "predicted_arrival": 5.0}])
    # Step means as in the test above (the sway averages out over each 0.5 s step): k = 2.
    assert out["steps_to_recover"] == 2
    assert 0.5 < out["time_to_recover"] < 1.6


def test_bad_push_direction_is_one_line(tmp_path):
    from hydrowalk.environment import load_environment

    path = tmp_path / "e.yaml"
    path.write_text("pushes: [{time: 1, direction: above}]\n")
    with pytest.raises(ConfigError) as info:
        load_environment(path)
    assert "pushes[0].direction" in str(info.value) and "left" in str(info.value)
