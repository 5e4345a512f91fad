"""``!SwingIk``: analytic two-link IK of the swing hip and knee for a swing-ankle target.

The thigh (hip -> knee) and shank (knee -> ankle, with its small forward offset) form
a two-link chain. The knee bends about the thigh's y axis, which is kept as close as
possible to the pelvis's lateral axis (the leg's plane of rotation, as in Cartwheel-3d's
IKVMC controller): the plane normal is the pelvis y axis made orthogonal to the
hip-to-target direction. The knee angle follows from the law of cosines; the hip
rotation maps the chain's hip-to-ankle vector onto the target direction in that plane.

Out-of-reach targets are clamped gracefully: the hip-to-target distance is limited to
[min_reach, max_reach] x the chain's extremes, keeping the direction, so a far target
gives an almost straight leg pointing at it and a too-close one a fully bent knee.
Desired joint velocities come from the IK of the target moved by its velocity over
``dt`` (bounded to +-``max_rate``). Hip targets are clamped to the joint limits.

Output ``swing_leg_targets`` = [valid, hip rpy (3, joint frame), knee angle,
hip velocity (3), knee velocity] consumed by ``!PdTracking``.
"""

import dataclasses
import math

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk._jit import njit
from hydrowalk.buffers import zeroed
from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.linear_ipm import SWING_FOOT_TARGET_SIZE
from hydrowalk.control.pd_tracking import SWING_LEG_TARGET_SIZE
from hydrowalk.control.rotations import matmul3, matmul3_nt, matmul3_tn, matrix_to_rpy3, rotation_log3
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import Skeleton
from hydrowalk.registry import REGISTRY


@dataclasses.dataclass
class SwingIk:
    """Two-link IK of the swing hip and knee towards the swing-foot target."""

    max_reach: float = 0.995
    """Largest hip-target distance as a fraction of the straight leg [-]. Default 0.995."""
    min_reach: float = 0.3
    """Smallest hip-target distance as a fraction of the straight leg [-]. Default 0.3."""
    dt: float = 1e-3
    """Look-ahead for the desired joint velocities [s]. Default 0.001."""
    max_rate: float = 5.0
    """Bound of each desired joint velocity [rad/s]. Default 5."""
    start_phase: float = 0.0
    """IK drives the swing leg from this phase on (before it, the reference's targets) [-]. Default 0."""


def two_link_ik(
    hip: np.ndarray, target: np.ndarray, normal: np.ndarray, thigh: np.ndarray, shank: np.ndarray, min_reach: float, max_reach: float
) -> tuple[np.ndarray, float]:
    """Thigh world rotation and knee angle (about the thigh y axis) putting the ankle at ``target``.

    ``thigh`` = hip-to-knee and ``shank`` = knee-to-ankle vectors in their body frames
    (zero pose: y components zero). Returns (R_W_thigh, knee angle).
    """
    R = np.empty((3, 3))
    f = lambda x: np.ascontiguousarray(x, dtype=float)  # noqa: E731
    knee = two_link_ik_kernel(f(hip), f(target), f(normal), f(thigh), f(shank), float(min_reach), float(max_reach), R)
    return R, knee


@njit
def two_link_ik_kernel(
    hip: np.ndarray,
    target: np.ndarray,
    normal: np.ndarray,
    thigh: np.ndarray,
    shank: np.ndarray,
    min_reach: float,
    max_reach: float,
    R: np.ndarray,
) -> float:
    """``two_link_ik``: writes R_W_thigh into ``R`` (3, 3) and returns the knee angle."""
    L1 = math.sqrt(thigh[0] * thigh[0] + thigh[1] * thigh[1] + thigh[2] * thigh[2])
    L2 = math.sqrt(shank[0] * shank[0] + shank[1] * shank[1] + shank[2] * shank[2])
    r0, r1, r2 = target[0] - hip[0], target[1] - hip[1], target[2] - hip[2]
    r = math.sqrt(r0 * r0 + r1 * r1 + r2 * r2)
    if r > 1e-9:
        d0, d1, d2 = r0 / r, r1 / r, r2 / r
    else:
        d0, d1, d2 = 0.0, 0.0, -1.0
    r = min(max(r, max(min_reach * (L1 + L2), abs(L1 - L2) + 1e-6)), max_reach * (L1 + L2))
    # Knee: |t + Ry(theta) s| = r with t = thigh, s = shank (both in the sagittal x-z plane).
    # |t + Ry s|^2 = L1^2 + L2^2 + 2 L1 L2 cos(theta - delta)  (t along -z).
    delta = math.atan2(shank[0], -shank[2]) - math.atan2(thigh[0], -thigh[2])
    c = min(max((r * r - L1 * L1 - L2 * L2) / (2 * L1 * L2), -1.0), 1.0)
    knee = delta + math.acos(c)
    ck, sk = math.cos(knee), math.sin(knee)
    # a = thigh + Ry(knee) shank: hip-to-ankle in the thigh frame (y = 0).
    a0 = thigh[0] + (ck * shank[0] + sk * shank[2])
    a2 = thigh[2] + (-sk * shank[0] + ck * shank[2])
    h = math.hypot(a0, a2)
    ah0, ah1 = a0 / h, a2 / h
    nd = normal[0] * d0 + normal[1] * d1 + normal[2] * d2
    n0, n1, n2 = normal[0] - nd * d0, normal[1] - nd * d1, normal[2] - nd * d2
    nn = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
    n0, n1, n2 = n0 / nn, n1 / nn, n2 / nn
    q0, q1, q2 = n1 * d2 - n2 * d1, n2 * d0 - n0 * d2, n0 * d1 - n1 * d0
    R[0, 0], R[1, 0], R[2, 0] = ah0 * d0 + ah1 * q0, ah0 * d1 + ah1 * q1, ah0 * d2 + ah1 * q2
    R[0, 1], R[1, 1], R[2, 1] = n0, n1, n2
    R[0, 2], R[1, 2], R[2, 2] = ah1 * d0 - ah0 * q0, ah1 * d1 - ah0 * q1, ah1 * d2 - ah0 * q2
    return knee


@njit
def _solve(R_p: np.ndarray, hip: np.ndarray, target: np.ndarray, leg: tuple, rpy: np.ndarray, R_rel: np.ndarray) -> float:
    """Clamped hip rpy (joint frame F) into ``rpy``, the thigh's rotation relative to the pelvis into ``R_rel``;
    returns the clamped knee angle. ``leg`` as in ``swing_ik_kernel``."""
    thigh, shank, F, hip_lower, hip_upper, knee_lower, knee_upper, min_reach, max_reach = leg
    R_thigh = np.empty((3, 3))
    normal = np.empty(3)
    normal[:] = R_p[:, 1]
    knee = two_link_ik_kernel(hip, target, normal, thigh, shank, min_reach, max_reach, R_thigh)
    matmul3_tn(R_p, R_thigh, R_rel)
    tmp = np.empty((3, 3))
    R_FM = np.empty((3, 3))
    matmul3_tn(F, R_rel, tmp)
    matmul3(tmp, F, R_FM)
    matrix_to_rpy3(R_FM, rpy)
    for a in range(3):
        rpy[a] = min(max(rpy[a], hip_lower[a]), hip_upper[a])
    return min(max(knee, knee_lower), knee_upper)


@njit
def swing_ik_kernel(
    R_p: np.ndarray,
    p_p: np.ndarray,
    v_p: np.ndarray,
    w_p: np.ndarray,
    hip_offset: np.ndarray,
    foot_target: np.ndarray,
    leg: tuple,
    dt: float,
    max_rate: float,
    out: np.ndarray,
) -> None:
    """``out`` = swing_leg_targets for the pelvis pose (R_p, p_p, v_p, w_p) and the hip at ``hip_offset`` in the pelvis.

    ``leg`` = (thigh, shank, F, hip_lower, hip_upper, knee_lower, knee_upper, min_reach, max_reach): the
    thigh and shank vectors, the hip joint frame, the hip and knee limits and the reach bounds."""
    F = leg[2]
    arm = np.empty(3)
    hip = np.empty(3)
    for a in range(3):
        arm[a] = R_p[a, 0] * hip_offset[0] + R_p[a, 1] * hip_offset[1] + R_p[a, 2] * hip_offset[2]
        hip[a] = p_p[a] + arm[a]
    rpy = np.empty(3)
    R_rel = np.empty((3, 3))
    knee = _solve(R_p, hip, foot_target[:3].copy(), leg, rpy, R_rel)
    # Desired velocities: the target moved by its velocity relative to the hip.
    hip_velocity = np.empty(3)
    hip_velocity[0] = v_p[0] + (w_p[1] * arm[2] - w_p[2] * arm[1])
    hip_velocity[1] = v_p[1] + (w_p[2] * arm[0] - w_p[0] * arm[2])
    hip_velocity[2] = v_p[2] + (w_p[0] * arm[1] - w_p[1] * arm[0])
    ahead = np.empty(3)
    for a in range(3):
        ahead[a] = foot_target[a] + (foot_target[3 + a] - hip_velocity[a]) * dt
    rpy2 = np.empty(3)
    R_rel2 = np.empty((3, 3))
    knee2 = _solve(R_p, hip, ahead, leg, rpy2, R_rel2)
    E = np.empty((3, 3))
    matmul3_nt(R_rel2, R_rel, E)
    w_rel = np.empty(3)
    rotation_log3(E, w_rel)
    out[0] = 1.0
    out[1:4] = rpy
    out[4] = knee
    for a in range(3):
        w_F = F[0, a] * (w_rel[0] / dt) + F[1, a] * (w_rel[1] / dt) + F[2, a] * (w_rel[2] / dt)
        out[5 + a] = min(max(w_F, -max_rate), max_rate)
    out[8] = min(max((knee2 - knee) / dt, -max_rate), max_rate)


class SwingIkSystem(LeafSystem):
    """Swing-foot target -> swing hip and knee targets.

    .. pydrake_system::

        name: SwingIk
        input_ports:
        - sensors
        - gait_phase
        - swing_foot_target
        output_ports:
        - swing_leg_targets
    """

    def __init__(self, plant, model, config: SwingIk, skeleton: Skeleton | None = None) -> None:
        super().__init__()
        sk = self.skeleton = skeleton or Skeleton(plant, model)
        self._cfg = config
        self._hips = (sk.j("l_hip"), sk.j("r_hip"))
        knee, ankle = sk.j("l_knee"), sk.j("l_ankle")
        hip = self._hips[0]
        self._thigh = sk.pos_in_parent[knee] - sk.pos_in_child[hip]
        self._shank = sk.pos_in_parent[ankle] - sk.pos_in_child[knee]
        self._F = sk.R_PF[self._hips[0]]
        self._hip_q = [np.flatnonzero(sk.dof_joint == h) for h in self._hips]
        self._knee_q = [np.flatnonzero(sk.dof_joint == sk.j(n))[0] for n in ("l_knee", "r_knee")]
        self._hip_offset = [np.ascontiguousarray(sk.pos_in_parent[h]) for h in self._hips]
        # ``swing_ik_kernel``'s leg per swing side, and where the pelvis's R, p, w and v start in the sensors vector.
        self._legs = [
            (self._thigh, self._shank, self._F, sk.lower[qs], sk.upper[qs], sk.lower[kq], sk.upper[kq], config.min_reach, config.max_reach)
            for qs, kq in zip(self._hip_q, self._knee_q, strict=True)
        ]
        n, pelvis = sk.n_bodies, sk.root_body
        self._pelvis_rows = (9 * pelvis, 9 * n + 3 * pelvis, 12 * n + 3 * pelvis, 15 * n + 3 * pelvis)
        self._sl = SensorLayout(sk.n_bodies)
        self._sensors = self.DeclareVectorInputPort("sensors", self._sl.size)
        self._phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
        self._target = self.DeclareVectorInputPort("swing_foot_target", SWING_FOOT_TARGET_SIZE)
        self.DeclareVectorOutputPort(
            "swing_leg_targets",
            SWING_LEG_TARGET_SIZE,
            self._calc,
            prerequisites_of_calc={self._sensors.ticket(), self._phase.ticket(), self._target.ticket()},
        )

    def evaluate(self, sensors: np.ndarray, gait_phase: np.ndarray, foot_target: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """The swing leg's targets (``SWING_LEG_TARGET_SIZE``), into ``out`` when given (zeroed here)."""
        cfg = self._cfg
        out = zeroed(out, SWING_LEG_TARGET_SIZE)
        if gait_phase[1] < cfg.start_phase:
            return out
        swing = 1 - round(float(gait_phase[0]))
        o_R, o_p, o_w, o_v = self._pelvis_rows
        swing_ik_kernel(
            sensors[o_R : o_R + 9].reshape(3, 3), sensors[o_p : o_p + 3], sensors[o_v : o_v + 3], sensors[o_w : o_w + 3],
            self._hip_offset[swing], foot_target, self._legs[swing], cfg.dt, cfg.max_rate, out,
        )  # fmt: skip
        return out

    def _calc(self, context: Context, output: BasicVector) -> None:
        self.evaluate(self._sensors.Eval(context), self._phase.Eval(context), self._target.Eval(context), output.get_mutable_value())


def make_swing_ik(config: SwingIk, ctx: BuildContext) -> SwingIkSystem:
    return SwingIkSystem(ctx.plant, ctx.model, config, skeleton=ctx.skeleton)


REGISTRY.add(SwingIk, make_swing_ik)
