"""The paper's objective, eq. (2), on logged samples — with graded failures.

    f_eval = sum_t (eta f_energ + beta f_drag + gamma f_acc)(1 + 0.1 R_ipm_alt) + f_speed + f_balance

per sample t of the evaluation window (samples are ``dt`` apart and the sum is
multiplied by ``dt``, so the motion terms are time integrals and do not depend on
the logging rate):

- f_energ = sum_i ||tau_i||, the torque of each joint (a ball joint's 3-vector norm);
- f_drag  = sum_i ||sum_j (P_j - P_i) x F_j||, each body's drag torque about its parent joint;
- f_acc   = sum_i M_i (0.25 thdd_d,i^2 + 0.75 thdd_i^2), M_i the mass of the joint's child body;
- R_ipm_alt = ||Delta|| / 0.09, the adaptive foot-placement offset against its bound; its factor
  0.1 is ``motion_cost``'s ``ipm_offset_weight`` (``OptimizationConfig.ipm_offset_weight``).

The paper's flat penalties (f_speed = 1e10 when |V - V_d| > 1 % of V_d; f_balance =
1e15 on any recovery step) give CMA-ES nothing to follow while most candidates fail:
every failing candidate ties. hydrowalk keeps the same tiers and ordering (a fall is
worse than a recovery step, which is worse than a speed miss, which is worse than any
motion cost) but grades inside each tier, so a better failure ranks better:

- fall at t_f of a run of length T: 1e16 (2 - t_f / T)           in [1e16, 2e16]
- n recovery steps:                 1e15 (1 + min(n, 8))          in [2e15, 9e15]
- speed error e > 1 % of V_d:       1e10 (1 + min(e / |V_d|, 10)) in [1e10, 1.1e11]
"""

import dataclasses

import numpy as np

IPM_OFFSET_BOUND = 0.09
"""max ||Delta|| of the paper's tests [m]."""

PAPER_IPM_OFFSET_WEIGHT = 0.1
"""The factor of R_ipm_alt in eq. (2) [-]."""

WEIGHT_PRESETS = {"default": (3.0, 6.0, 1.0), "drag": (2.0, 8.0, 1.0), "energy": (4.0, 5.0, 1.0)}
"""(eta, beta, gamma): the paper's final weights and the two presets of its section 8.1."""


@dataclasses.dataclass
class ObjectiveWeights:
    eta: float = 3.0
    """Weight of the energy term f_energ."""
    beta: float = 6.0
    """Weight of the drag term f_drag."""
    gamma: float = 1.0
    """Weight of the smoothness term f_acc."""


def joint_torque_norms(tau: np.ndarray, joint_slices: list[slice]) -> np.ndarray:
    """(n samples, nv) generalized forces -> (n samples,) sum over joints of each joint's torque norm."""
    return np.sum([np.linalg.norm(tau[:, s], axis=1) for s in joint_slices], axis=0)


def drag_torque_norms(drag_torque: np.ndarray) -> np.ndarray:
    """(n, nb*3) per-body drag torques about parent joints -> (n,) sum of norms."""
    n = drag_torque.shape[0]
    return np.linalg.norm(drag_torque.reshape(n, -1, 3), axis=2).sum(axis=1)


def acceleration_cost(qdd: np.ndarray, qdd_desired: np.ndarray, joint_slices: list[slice], joint_masses: np.ndarray) -> np.ndarray:
    """(n,) sum_i M_i (0.25 |thdd_d,i|^2 + 0.75 |thdd_i|^2) over joints."""
    out = np.zeros(qdd.shape[0])
    for s, m in zip(joint_slices, joint_masses, strict=True):
        out += m * (0.25 * np.sum(qdd_desired[:, s] ** 2, axis=1) + 0.75 * np.sum(qdd[:, s] ** 2, axis=1))
    return out


def motion_cost(
    dt: float,
    weights: ObjectiveWeights,
    energy: np.ndarray,
    drag: np.ndarray,
    acc: np.ndarray,
    ipm_offset: np.ndarray | None,
    ipm_offset_weight: float = PAPER_IPM_OFFSET_WEIGHT,
) -> float:
    """sum_t (eta f_energ + beta f_drag + gamma f_acc)(1 + w R_ipm_alt) dt, w = 0.1 in the paper."""
    r = np.zeros_like(energy) if ipm_offset is None else np.linalg.norm(ipm_offset.reshape(len(energy), -1), axis=1) / IPM_OFFSET_BOUND
    return float(np.sum((weights.eta * energy + weights.beta * drag + weights.gamma * acc) * (1.0 + ipm_offset_weight * r)) * dt)


def penalty(fell: bool, fall_time: float | None, duration: float, recovery_steps: int, speed_error: float, target_speed: float) -> float:
    """Graded versions of the paper's f_speed and f_balance, plus a fall tier (see module doc)."""
    if fell:
        t = 0.0 if fall_time is None else min(max(fall_time, 0.0), duration)
        return 1e16 * (2.0 - t / duration)
    out = 0.0
    if recovery_steps > 0:
        out += 1e15 * (1.0 + min(recovery_steps, 8))
    scale = max(abs(target_speed), 1e-6)
    if speed_error > 0.01 * scale:
        out += 1e10 * (1.0 + min(speed_error / scale, 10.0))
    return out
