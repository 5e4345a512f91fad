"""Batched rotation helpers (numpy, no Python loops over joints) and their fixed-size numba kernels."""

import math

import numpy as np

from hydrowalk._jit import njit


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


# --- fixed-size kernels (numba) ------------------------------------------------------
# One rotation at a time, for the controller blocks' compiled kernels. They compute the
# same expressions as the batched numpy functions above (tests/test_control_fast_paths.py).


@njit
def rpy_to_matrix3(r: float, p: float, y: float, out: np.ndarray) -> None:
    """``out`` (3, 3) = Rz(y) Ry(p) Rx(r)."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    out[0, 0] = cy * cp
    out[0, 1] = cy * sp * sr - sy * cr
    out[0, 2] = cy * sp * cr + sy * sr
    out[1, 0] = sy * cp
    out[1, 1] = sy * sp * sr + cy * cr
    out[1, 2] = sy * sp * cr - cy * sr
    out[2, 0] = -sp
    out[2, 1] = cp * sr
    out[2, 2] = cp * cr


@njit
def matrix_to_rpy3(R: np.ndarray, out: np.ndarray) -> None:
    """``out`` (3,) = roll, pitch, yaw of ``R`` (pitch in [-pi/2, pi/2])."""
    out[0] = math.atan2(R[2, 1], R[2, 2])
    out[1] = math.asin(min(max(-R[2, 0], -1.0), 1.0))
    out[2] = math.atan2(R[1, 0], R[0, 0])


@njit
def rotation_log3(R: np.ndarray, out: np.ndarray) -> None:
    """``out`` (3,) = rotation vector of ``R`` (angle in [0, pi])."""
    cos = min(max(0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1.0), -1.0), 1.0)
    angle = math.acos(cos)
    sin = math.sin(angle)
    if sin < 1e-6 and angle > 1.0:
        # Axis from the symmetric part: R + I = 2 a a^T at angle pi.
        k = 0
        for i in range(1, 3):
            if R[i, i] > R[k, k]:
                k = i
        skk = 0.5 * (R[k, k] + 1.0)
        norm = math.sqrt(max(skk, 1e-12))
        for i in range(3):
            s_ik = 0.5 * (R[i, k] + (1.0 if i == k else 0.0))
            out[i] = s_ik / norm * angle
        return
    scale = 0.5 + angle**2 / 12.0 if sin < 1e-6 else angle / (2.0 * sin)
    out[0] = (R[2, 1] - R[1, 2]) * scale
    out[1] = (R[0, 2] - R[2, 0]) * scale
    out[2] = (R[1, 0] - R[0, 1]) * scale


@njit
def axis_angle_to_matrix3(w0: float, w1: float, w2: float, out: np.ndarray) -> None:
    """``out`` (3, 3) = exp of the rotation vector (w0, w1, w2) (Rodrigues, as ``axis_angle_to_matrix``)."""
    angle = math.sqrt(w0 * w0 + w1 * w1 + w2 * w2)
    safe = 1.0 if angle < 1e-12 else angle
    k0, k1, k2 = w0 / safe, w1 / safe, w2 / safe
    s, c = math.sin(angle), 1.0 - math.cos(angle)
    # K K = k k^T - |k|^2 I.
    kk = k0 * k0 + k1 * k1 + k2 * k2
    out[0, 0] = 1.0 + c * (k0 * k0 - kk)
    out[1, 1] = 1.0 + c * (k1 * k1 - kk)
    out[2, 2] = 1.0 + c * (k2 * k2 - kk)
    out[0, 1] = -s * k2 + c * k0 * k1
    out[1, 0] = s * k2 + c * k0 * k1
    out[0, 2] = s * k1 + c * k0 * k2
    out[2, 0] = -s * k1 + c * k0 * k2
    out[1, 2] = -s * k0 + c * k1 * k2
    out[2, 1] = s * k0 + c * k1 * k2


@njit
def matmul3(A: np.ndarray, B: np.ndarray, out: np.ndarray) -> None:
    """``out`` = A B for 3 x 3 matrices (``out`` must not alias A or B)."""
    for i in range(3):
        for j in range(3):
            out[i, j] = A[i, 0] * B[0, j] + A[i, 1] * B[1, j] + A[i, 2] * B[2, j]


@njit
def matmul3_tn(A: np.ndarray, B: np.ndarray, out: np.ndarray) -> None:
    """``out`` = A^T B for 3 x 3 matrices (``out`` must not alias A or B)."""
    for i in range(3):
        for j in range(3):
            out[i, j] = A[0, i] * B[0, j] + A[1, i] * B[1, j] + A[2, i] * B[2, j]


@njit
def matmul3_nt(A: np.ndarray, B: np.ndarray, out: np.ndarray) -> None:
    """``out`` = A B^T for 3 x 3 matrices (``out`` must not alias A or B)."""
    for i in range(3):
        for j in range(3):
            out[i, j] = A[i, 0] * B[j, 0] + A[i, 1] * B[j, 1] + A[i, 2] * B[j, 2]
