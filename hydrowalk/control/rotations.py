"""Batched rotation helpers (numpy, no Python loops over joints)."""

import numpy as np


def rpy_to_matrix(rpy: np.ndarray) -> np.ndarray:
    """(n, 3) roll-pitch-yaw -> (n, 3, 3) rotation matrices, R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy[:, 0], rpy[:, 1], rpy[:, 2]
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    R = np.empty((rpy.shape[0], 3, 3))
    R[:, 0, 0] = cy * cp
    R[:, 0, 1] = cy * sp * sr - sy * cr
    R[:, 0, 2] = cy * sp * cr + sy * sr
    R[:, 1, 0] = sy * cp
    R[:, 1, 1] = sy * sp * sr + cy * cr
    R[:, 1, 2] = sy * sp * cr - cy * sr
    R[:, 2, 0] = -sp
    R[:, 2, 1] = cp * sr
    R[:, 2, 2] = cp * cr
    return R


def matrix_to_rpy(R: np.ndarray) -> np.ndarray:
    """(n, 3, 3) -> (n, 3) roll-pitch-yaw (pitch in [-pi/2, pi/2])."""
    pitch = np.arcsin(np.clip(-R[:, 2, 0], -1.0, 1.0))
    roll = np.arctan2(R[:, 2, 1], R[:, 2, 2])
    yaw = np.arctan2(R[:, 1, 0], R[:, 0, 0])
    return np.stack([roll, pitch, yaw], axis=1)


def rotation_log(R: np.ndarray) -> np.ndarray:
    """(n, 3, 3) -> (n, 3) rotation vectors (axis * angle, angle in [0, pi])."""
    trace = R[:, 0, 0] + R[:, 1, 1] + R[:, 2, 2]
    cos = np.clip(0.5 * (trace - 1.0), -1.0, 1.0)
    angle = np.arccos(cos)
    w = np.stack([R[:, 2, 1] - R[:, 1, 2], R[:, 0, 2] - R[:, 2, 0], R[:, 1, 0] - R[:, 0, 1]], axis=1)
    sin = np.sin(angle)
    small = sin < 1e-6
    scale = np.where(small, 0.5 + angle**2 / 12.0, angle / (2.0 * np.where(small, 1.0, sin)))
    out = w * scale[:, None]
    near_pi = small & (angle > 1.0)
    if np.any(near_pi):
        # Axis from the symmetric part: R + I = 2 a a^T at angle pi.
        for i in np.flatnonzero(near_pi):
            S = 0.5 * (R[i] + np.eye(3))
            k = int(np.argmax(np.diag(S)))
            a = S[:, k] / np.sqrt(max(S[k, k], 1e-12))
            out[i] = a * angle[i]
    return out
