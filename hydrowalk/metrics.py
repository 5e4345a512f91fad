"""Run metrics from telemetry arrays: pure functions, unit-tested on synthetic logs."""

import dataclasses
import math

import numpy as np

from hydrowalk.scenario import Target
from hydrowalk.targets import target_at

FOOT_REST_HEIGHT = 0.033
"""Height of a foot's COM above the floor when it rests flat (Bip sole offset) [m]."""


def character_frame_velocity(com_velocity: np.ndarray, heading: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sagittal and coronal components of world COM velocities given pelvis yaw."""
    c, s = np.cos(heading), np.sin(heading)
    vx, vy = com_velocity[:, 0], com_velocity[:, 1]
    return c * vx + s * vy, -s * vx + c * vy


def second_half(time: np.ndarray) -> np.ndarray:
    """Mask of samples in the second half of the simulated span."""
    if time.size == 0:
        return np.zeros(0, dtype=bool)
    mid = time[0] + 0.5 * (time[-1] - time[0])
    return time >= mid


def speed_errors(time: np.ndarray, com_velocity: np.ndarray, heading: np.ndarray, target: Target) -> dict[str, float]:
    """Mean character-frame COM speeds over the second half and their error against the targets in force."""
    if time.size < 2:
        return {"mean_sagittal_speed": math.nan, "sagittal_speed_error": math.nan, "mean_coronal_speed": math.nan, "coronal_speed_error": math.nan}
    sag, cor = character_frame_velocity(com_velocity, heading)
    mask = second_half(time)
    targets = np.array([target_at(target, t) for t in time[mask]])
    return {
        "mean_sagittal_speed": float(np.mean(sag[mask])),
        "sagittal_speed_error": float(abs(np.mean(sag[mask] - targets[:, 0]))),
        "mean_coronal_speed": float(np.mean(cor[mask])),
        "coronal_speed_error": float(abs(np.mean(cor[mask] - targets[:, 1]))),
    }


def energy(torques: np.ndarray | None, period: float) -> float:
    """Sum over samples of ||tau|| * period [N m s]."""
    if torques is None or len(torques) == 0:
        return 0.0
    return float(np.sum(np.linalg.norm(torques, axis=1)) * period)


def count_rising_edges(flag: np.ndarray | None) -> int:
    if flag is None or len(flag) == 0:
        return 0
    f = np.asarray(flag).reshape(len(flag), -1)[:, 0] > 0.5
    return int(np.count_nonzero(f[1:] & ~f[:-1]) + (1 if f[0] else 0))


def foot_strikes(gait_phase: np.ndarray | None) -> int:
    """Number of stance swaps, from the logged step index (gait_phase[:, 2])."""
    if gait_phase is None or len(gait_phase) == 0:
        return 0
    steps = np.asarray(gait_phase)[:, 2]
    return int(steps[-1] - steps[0])


def max_swing_foot_height(feet: np.ndarray | None) -> float:
    """Highest lift of either foot's COM above its resting height [m]."""
    if feet is None or len(feet) == 0:
        return 0.0
    return float(max(0.0, np.max(feet[:, :, 2]) - FOOT_REST_HEIGHT))


def compute_metrics(logs: dict[str, np.ndarray], target: Target, period: float) -> dict:
    time = logs.get("time", np.zeros(0))
    out: dict = {}
    out.update(speed_errors(time, logs.get("com_velocity", np.zeros((0, 3))), logs.get("heading", np.zeros(0)), target))
    out["foot_strikes"] = foot_strikes(logs.get("gait_phase"))
    out["recovery_steps"] = count_rising_edges(logs.get("recovery"))
    out["max_swing_foot_height"] = max_swing_foot_height(logs.get("feet"))
    out["energy"] = energy(logs.get("applied_generalized_force"), period)
    com = logs.get("com")
    out["lateral_drift"] = float(com[-1, 1] - com[0, 1]) if com is not None and len(com) else 0.0
    out["distance"] = float(com[-1, 0] - com[0, 0]) if com is not None and len(com) else 0.0
    out["schedule_settling"] = schedule_settling(logs, target)
    return out


SETTLE_TOLERANCE = 0.05
"""A step has settled to a speed once its mean sagittal speed is within this of it [m/s]."""
SETTLE_HOLD = 5
"""Steps in a row within SETTLE_TOLERANCE that count as settled (a passing overshoot does not)."""


def step_mean_speeds(logs: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(start time, mean sagittal COM speed, mean logged sagittal target) of every logged step.

    Steps are the runs of equal step index in ``gait_phase[:, 2]``; empty arrays without a gait phase."""
    gait = logs.get("gait_phase")
    time = logs.get("time", np.zeros(0))
    if gait is None or len(gait) == 0 or len(gait) != len(time):
        return np.zeros(0), np.zeros(0), np.zeros(0)
    sag, _ = character_frame_velocity(logs["com_velocity"], logs["heading"])
    target = logs["target"][:, 0] if "target" in logs else np.zeros_like(time)
    steps = np.asarray(gait)[:, 2]
    edges = np.concatenate(([0], np.flatnonzero(np.diff(steps) != 0) + 1, [len(steps)]))
    counts = np.diff(edges)
    starts = time[edges[:-1]]
    means = np.add.reduceat(sag, edges[:-1]) / counts
    targets = np.add.reduceat(target, edges[:-1]) / counts
    return starts, means, targets


def steps_to_within(change: float, starts: np.ndarray, means: np.ndarray, goal: np.ndarray, tol: float = SETTLE_TOLERANCE) -> int | None:
    """Steps after the one containing ``change`` until the first whose mean speed is within ``tol`` of
    ``goal`` (1 = the first whole step after it); None if none is."""
    after = starts > change
    inside = np.flatnonzero(np.abs(means[after] - goal[after]) <= tol)
    return int(inside[0] + 1) if inside.size else None


def steps_to_settle(
    change: float, starts: np.ndarray, means: np.ndarray, goal: np.ndarray, tol: float = SETTLE_TOLERANCE, hold: int = SETTLE_HOLD
) -> int | None:
    """Like ``steps_to_within`` but counted to the first of ``hold`` steps in a row within ``tol``."""
    after = starts > change
    inside = (np.abs(means[after] - goal[after]) <= tol).astype(int)
    if inside.size < hold:
        return None
    runs = np.convolve(inside, np.ones(hold, int), mode="valid")
    full = np.flatnonzero(runs == hold)
    return int(full[0] + 1) if full.size else None


def settling_after(times: list[float], starts: np.ndarray, means: np.ndarray, goal: np.ndarray) -> list[dict]:
    """Per change time: ``steps_to_within`` and ``steps_to_settle`` of the step speeds against ``goal``."""
    return [
        {
            "time": float(t),
            "steps_to_within": steps_to_within(t, starts, means, goal),
            "steps_to_settle": steps_to_settle(t, starts, means, goal),
        }
        for t in times
    ]


def liquid_settling(logs: dict[str, np.ndarray], change_times: list[float]) -> list[dict]:
    """Per liquid change inside the run: the steps until the step speed is first within
    SETTLE_TOLERANCE of the commanded speed and until SETTLE_HOLD steps in a row are."""
    starts, means, targets = step_mean_speeds(logs)
    time = logs.get("time", np.zeros(0))
    if starts.size == 0:
        return []
    return settling_after([t for t in change_times if 0.0 < t <= time[-1]], starts, means, targets)


def schedule_settling(logs: dict[str, np.ndarray], target: Target) -> list[dict]:
    """Per sagittal-speed change of the schedule inside the run: the steps until the step speed is
    first within SETTLE_TOLERANCE of the *scheduled* speed (not the ramped command) and until
    SETTLE_HOLD steps in a row are; None where it does not happen before the run ends."""
    starts, means, _ = step_mean_speeds(logs)
    time = logs.get("time", np.zeros(0))
    if starts.size == 0:
        return []
    jump = dataclasses.replace(target, max_speed_rate=0.0)
    scheduled = np.array([target_at(jump, float(t))[0] for t in starts])
    changes = [c for c in target.schedule if c.sagittal_speed is not None and 0.0 < c.time <= time[-1]]
    counts = settling_after([c.time for c in changes], starts, means, scheduled)
    return [{**row, "sagittal_speed": float(c.sagittal_speed)} for c, row in zip(changes, counts, strict=True)]


RECOVERY_TOLERANCE = 0.05
"""A push is recovered from once the speed is back within this of the target [m/s]."""


def push_metrics(logs: dict[str, np.ndarray], target: Target, pushes: list[dict]) -> dict:
    """Per-push speed deviation and recovery, from the push's predicted arrival to the next push.

    Deviation is the norm of (character-frame COM velocity - target velocity). Recovery
    is judged on the averaged velocity, whose error against the target must be within
    RECOVERY_TOLERANCE: per step when a gait phase is logged (``steps_to_recover``: steps after
    the impact until one whose mean velocity is within it), and on a 0.5 s moving average
    (``time_to_recover``). None means not recovered. The velocity is averaged before the norm
    is taken, so the gait's own sway within a step (sideways and fore-aft, zero on average) does
    not count as a deviation.
    """
    time = logs.get("time", np.zeros(0))
    out: dict = {"pushes": [], "max_speed_deviation_after_push": None, "steps_to_recover": None, "time_to_recover": None}
    if not pushes or time.size < 2:
        out["pushes"] = pushes
        return out
    sag, cor = character_frame_velocity(logs["com_velocity"], logs["heading"])
    targets = np.array([target_at(target, t) for t in time])
    error = np.stack([sag - targets[:, 0], cor - targets[:, 1]], axis=1)
    deviation = np.hypot(error[:, 0], error[:, 1])
    gait = logs.get("gait_phase")
    period = float(time[1] - time[0])
    records = []
    for k, push in enumerate(pushes):
        start = push["predicted_arrival"]
        end = pushes[k + 1]["time"] if k + 1 < len(pushes) else time[-1] + period
        window = (time >= start) & (time < end)
        record = dict(push)
        record["max_speed_deviation"] = float(deviation[window].max()) if window.any() else None
        record["time_to_recover"] = None
        record["steps_to_recover"] = None
        if window.any():
            idx = np.flatnonzero(window)
            n = max(1, round(0.5 / period))
            kernel = np.ones(n) / n
            smooth = np.hypot(*(np.convolve(error[:, a], kernel, mode="full")[: len(error)] for a in range(2)))
            ok = idx[(smooth[idx] <= RECOVERY_TOLERANCE) & (time[idx] >= start + 0.5)]
            record["time_to_recover"] = float(time[ok[0]] - start) if ok.size else None
            if gait is not None and len(gait) == len(time):
                steps = gait[:, 2]
                first = steps[idx[0]]
                for step in np.unique(steps[idx]):
                    in_step = window & (steps == step)
                    if step > first and np.hypot(*error[in_step].mean(axis=0)) <= RECOVERY_TOLERANCE:
                        record["steps_to_recover"] = int(step - first)
                        break
        records.append(record)
    out["pushes"] = records
    devs = [r["max_speed_deviation"] for r in records if r["max_speed_deviation"] is not None]
    out["max_speed_deviation_after_push"] = max(devs) if devs else None
    out["steps_to_recover"] = records[0]["steps_to_recover"] if len(records) == 1 else [r["steps_to_recover"] for r in records]
    out["time_to_recover"] = records[0]["time_to_recover"] if len(records) == 1 else [r["time_to_recover"] for r in records]
    return out
