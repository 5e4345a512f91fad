"""tools/traction_steps.py's per-step figures on hand-made telemetry: each against its definition."""

import numpy as np
import pytest

from tests.tools_loader import load_tool

traction = load_tool("traction_steps")

KNEES = (23, 30)


def logs(n: int = 40, heading: float = 0.3) -> dict:
    """Two steps of ``n`` samples: left stance, then right; the stance foot slides 1 mm a sample while loaded."""
    t = np.arange(2 * n) * 0.01
    phase = np.concatenate([np.linspace(0, 0.99, n)] * 2)
    stance = np.repeat([0.0, 1.0], n)
    c, s = np.cos(heading), np.sin(heading)
    drag = np.zeros((2 * n, 15, 3))
    drag[:, 3, :2] = [-60.0 * c, -60.0 * s]  # 60 N backwards on one body, 40 N on another
    drag[:, 9, :2] = [-40.0 * c, -40.0 * s]
    load = np.zeros((2 * n, 2))
    load[:n, 0] = np.linspace(500.0, 100.0, n)
    load[n:, 1] = 300.0
    load[:n, 1] = 20.0  # the swing foot touching lightly: in the feet's load, not in the stance ratio
    friction = np.zeros((2 * n, 2, 2))
    friction[:n, 0] = [60.0, 80.0]  # |F| = 100 N
    friction[n:, 1] = [150.0, 0.0]
    feet = np.zeros((2 * n, 2, 3))
    feet[:n, 0, 0] = np.arange(n) * 1e-3
    feet[n:, 1, 1] = np.arange(n) * 2e-3
    feet[n + n // 2 :, 1, 1] = feet[n + n // 2 - 1, 1, 1]  # the right foot stops halfway
    tau = np.zeros((2 * n, 34))
    tau[:, KNEES[0]] = np.linspace(-150.0, 20.0, 2 * n)
    tau[:, KNEES[1]] = 90.0
    curves = np.zeros((2 * n, 26))
    curves[:n, 22], curves[n:, 22] = 0.01, -0.02
    pelvis = np.zeros((2 * n, 3))
    pelvis[:, 2] = 1.0 - 0.001 * np.arange(2 * n)
    speed = np.where(np.arange(2 * n) < n, 0.5, 0.7)
    return {
        "time": t,
        "gait_phase": np.column_stack([stance, phase, stance, np.zeros(2 * n)]),
        "heading": np.full(2 * n, heading),
        "com_velocity": np.column_stack([speed * c, speed * s, np.zeros(2 * n)]),
        "drag_force": drag.reshape(2 * n, 45),
        "foot_load": load,
        "foot_friction": friction,
        "feet": feet,
        "applied_generalized_force": tau,
        "learned_velocity_curves": curves,
        "target": np.tile([0.6, 0.0, 0.1], (2 * n, 1)),
        "pelvis": pelvis,
    }


def test_per_step_figures_follow_their_definitions():
    n = 40
    data = logs(n)
    left, right = traction.per_step(data, KNEES)
    assert (left["step"], left["stance"], right["stance"]) == (0, "left", "right")
    assert left["v"] == pytest.approx(0.5) and right["v"] == pytest.approx(0.7)
    assert left["drag"] == pytest.approx(-100.0) and right["drag"] == pytest.approx(-100.0)
    # Both feet's load: the left ramp's mean plus the touching swing foot.
    assert left["load"] == pytest.approx(300.0 + 20.0, abs=0.05)
    assert left["demand"] == pytest.approx(100.0 / 320.0, abs=1e-3)
    assert right["demand"] == pytest.approx(100.0 / 300.0, abs=1e-3)
    # |F| / N over the samples loaded above 50 N: 100 N over a ramp 500 -> 100 N (all loaded).
    ramp = np.linspace(500.0, 100.0, n)
    assert left["ratio_p90"] == pytest.approx(np.percentile(100.0 / ramp, 90), abs=1e-3)
    assert right["ratio_p90"] == pytest.approx(0.5)
    mid = (np.linspace(0, 0.99, n) > 0.2) & (np.linspace(0, 0.99, n) < 0.6)
    assert left["min_load"] == pytest.approx(ramp[mid].min(), abs=0.05)
    # 1 mm a sample between loaded samples; the right foot 2 mm a sample for its first half.
    assert left["slip_mm"] == pytest.approx((n - 1) * 1.0, abs=0.05)
    assert right["slip_mm"] == pytest.approx((n // 2 - 1) * 2.0, abs=0.05)
    assert left["pelvis_min"] == pytest.approx(1.0 - 0.001 * (n - 1), abs=5e-4)
    assert left["knee_max"] == pytest.approx(150.0) and right["knee_max"] == pytest.approx(90.0)
    assert (left["k_off"], right["k_off"]) == (pytest.approx(0.01), pytest.approx(-0.02))


def test_an_unloaded_foot_does_not_count_as_slipping():
    data = logs()
    data["foot_load"][:, :] = 10.0
    left, right = traction.per_step(data, KNEES)
    assert left["slip_mm"] == 0.0 and right["slip_mm"] == 0.0
    assert left["ratio_p90"] is None


def test_phase_bins_split_the_ratio_load_and_drag_by_phase():
    """tools/traction_phases.py on the same telemetry: each bin's figures against their definitions."""
    phases = load_tool("traction_phases")
    n = 40
    data = logs(n)
    phi = np.linspace(0, 0.99, n)
    data["com"] = np.column_stack([np.zeros((2 * n, 2)), np.full(2 * n, 1.02)])
    data["foot_placement_state"] = np.tile([0.0, -0.03, 0.0], (2 * n, 1))
    # Body 3 (60 N back) is on no leg; body 9 (r_upper_leg, 40 N back) is the swing leg's in the left stance.
    names = ["pelvis", "torso", "head", "l_upper_arm", "l_lower_arm", "r_upper_arm", "r_lower_arm"]
    names += ["l_upper_leg", "l_lower_leg", "r_upper_leg", "r_lower_leg", "l_foot", "r_foot", "l_toes", "r_toes"]
    data["drag_force"] = data["drag_force"].reshape(2 * n, 15, 3)
    data["drag_force"][:, 9, 2] = 25.0
    data["drag_force"] = data["drag_force"].reshape(2 * n, 45)
    left, right = phases.per_step(data, names, 4)
    assert (left["stance"], right["stance"]) == ("left", "right")
    assert left["demand"] == pytest.approx(100.0 / 320.0, abs=1e-3)
    assert (left["k_off"], left["delta_s"]) == (pytest.approx(0.01), pytest.approx(-0.03))
    ramp = np.linspace(500.0, 100.0, n)
    heading = 0.3
    forward = 60.0 * np.cos(heading) + 80.0 * np.sin(heading)  # the left foot's friction along the heading
    for k, b in enumerate(left["bins"]):
        m = (phi >= 0.2 * k) & (phi < 0.2 * (k + 1))
        assert b["phase"] == pytest.approx(0.2 * k)
        assert b["ratio"] == pytest.approx(forward / ramp[m].mean(), abs=1e-3)
        assert b["friction_x"] == pytest.approx(forward, abs=0.05)
        assert b["load"] == pytest.approx(ramp[m].mean() + 20.0, abs=0.05)
        assert b["drag_x"] == pytest.approx(-100.0) and b["swing_x"] == pytest.approx(-40.0)
        assert b["drag_z"] == pytest.approx(25.0) and b["com_z"] == pytest.approx(1.02)
    # In the right stance the swing leg is the left one, which drags nothing here.
    assert all(b["swing_x"] == pytest.approx(0.0) for b in right["bins"])
    assert right["bins"][0]["ratio"] == pytest.approx(150.0 * np.cos(heading) / 300.0, abs=1e-3)
