"""tools/push_side_steps.py's two-axis step table on hand-made samples: each figure against its definition."""

import pytest

from tests.tools_loader import load_tool

side = load_tool("push_side_steps")


def sample(t: float, step: int, stance: int, phase: float, **extra) -> dict:
    row = {
        "time": t,
        "step": step,
        "stance": stance,
        "phase": phase,
        "recovery": 0,
        "ipm": 0,
        "v_x": 0.6,
        "v_y": 0.0,
        "com_x": 0.0,
        "com_y": 0.0,
        "swing_x": 0.0,
        "swing_y": 0.0,
        "target_x": 0.0,
        "target_y": 0.0,
        "capture_x": 0.0,
        "capture_y": 0.0,
        "force_x": 0.0,
        "force_y": 0.0,
        "saturated": [],
        "load": [0.0, 0.0],
        "pelvis_z": 1.0,
        "stance_foot_speed": 0.0,
        "k_off": [0.0, 0.0],
        "delta_avg": [0.0, 0.0],
    }
    row.update(extra)
    return row


def test_balance_steps_follow_their_definitions():
    n = 10
    rows = []
    for i in range(n):  # left stance, 0.01 s apart; the IPM on and the tuner's force at its bound in the second half
        late = i >= n // 2
        rows.append(
            sample(
                0.01 * i,
                4,
                0,
                i / n,
                ipm=int(late),
                recovery=1,
                force_x=-60.0 if late else -10.0,
                force_y=100.0 if i == n - 1 else 50.0,
                saturated=["l_knee"] if i in (2, 3) else (["r_hip[1]"] if i == 7 else []),
                load=[400.0 - 30.0 * i, 5.0],
                pelvis_z=1.0 - 0.01 * i,
                stance_foot_speed=0.2 if i == 9 else 0.01 * i,
                swing_x=0.1 * i,
                target_x=0.3,
                capture_x=0.25,
                swing_y=-0.1,
                target_y=-0.15,
                capture_y=-0.2,
                com_x=-0.05 if i == 0 else 0.0,
                v_y=0.3 if i == 0 else 0.0,
                k_off=[0.01 * i, 0.0],
            )
        )
    rows.append(sample(0.1, 5, 1, 0.0))
    rows.append(sample(0.11, 5, 1, 0.1, load=[0.0, 300.0]))
    rows.append(sample(0.12, 5, 1, 0.2, load=[0.0, 300.0]))
    first, second = side.per_step_balance(rows)
    assert first["step"] == 4 and first["stance"] == "l" and first["recovery"] == 1
    assert first["duration"] == pytest.approx(0.1)  # to the next step's first sample
    assert first["ipm_share"] == pytest.approx(0.5)
    assert first["v0"] == [0.6, 0.3] and first["com0"] == [-0.05, 0.0]
    assert first["strike_swing"] == [pytest.approx(0.9), -0.1]  # the last sample before the strike
    assert first["strike_target"] == [0.3, -0.15] and first["strike_capture"] == [0.25, -0.2]
    assert first["force_at_bound"] == [0.5, 0.1]
    assert first["saturated"] == {"l_knee": 2, "r_hip[1]": 1}
    # middle half: phases 0.3-0.7 (samples 3-7), stance load 400 - 30 i
    assert first["min_load"] == pytest.approx(400.0 - 30.0 * 7)
    assert first["min_pelvis_z"] == pytest.approx(0.91)
    # the slide counts only while the stance foot carries more than 50 N: sample 9 carries 130 N
    assert first["max_slide"] == pytest.approx(0.2)
    assert first["k_off"] == [pytest.approx(0.09), 0.0]
    assert second["duration"] == pytest.approx(0.02)  # the last step ends at its last sample
    assert second["max_slide"] == pytest.approx(0.0)


def test_balance_steps_give_the_swing_twist_and_the_hand_over_share():
    rows = []
    for i in range(10):  # the excess changes the swing hip's axial torque by 295 N m in samples 1-3, by 20 N m (the threshold) in 4
        twist = [-0.1, -0.5, -0.9, -1.0, -0.6, 0.0, 0.4, 0.5, 0.3, 0.2][i]
        own = 300.0 if i in (1, 2, 3) else (25.0 if i == 4 else 5.0)
        rows.append(sample(0.01 * i, 7, 0, i / 10, swing_hip_q=[-0.3, 0.1, twist], swing_twist_pd=5.0, swing_twist_own_pd=own))
    for i in range(3):
        rows.append(sample(0.1 + 0.01 * i, 8, 1, 0.1 * i, swing_hip_q=[-0.1, 0.1, 0.0], swing_twist_pd=0.0, swing_twist_own_pd=0.0))
    first, second = side.per_step_balance(rows)
    assert first["twist_range"] == [-1.0, 0.5]
    assert first["strike_twist"] == 0.2  # the last sample before the strike
    assert first["handover_share"] == pytest.approx(0.3)
    assert second["handover_share"] == 0.0
    assert side.per_step_balance([sample(0.0, 1, 0, 0.0), sample(0.01, 1, 0, 0.1), sample(0.02, 1, 0, 0.2)])[0]["twist_range"] is None


def test_balance_steps_give_the_blocked_share_the_weight_share_and_the_shallow_bound_share():
    rows = []
    for i in range(10):  # the twist bound changes the swing hip's axial torque by 186 N m in samples 2-4; the shallow bound in force from sample 6
        unbounded = -67.0 if i in (2, 3, 4) else 119.0
        rows.append(
            sample(
                0.01 * i, 3, 0, i / 10, swing_twist_pd=119.0, swing_twist_own_pd=119.0, swing_twist_unbounded_pd=unbounded,
                weight_share=0.86 + 0.005 * i, shallow_bound=int(i >= 6),
            )
        )  # fmt: skip
    rows.append(sample(0.1, 4, 1, 0.0))
    (first,) = side.per_step_balance(rows)
    assert first["blocked_share"] == pytest.approx(0.3)
    assert first["weight_share_range"] == [pytest.approx(0.86), pytest.approx(0.905)]
    assert first["shallow_bound_share"] == pytest.approx(0.4)
    assert side.kept_samples(rows, 0.02, 0.05) == rows[2:6]
