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

from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.linear_ipm import SWING_FOOT_TARGET_SIZE
from hydrowalk.control.pd_tracking import SWING_LEG_TARGET_SIZE
from hydrowalk.control.rotations import matrix_to_rpy, rotation_log
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import Skeleton, clamp, clip, cross
from hydrowalk.registry import REGISTRY


@dataclasses.dataclass
class SwingIk:
    """Two-link IK of the swing hip and knee towards the swing-foot target."""

    max_reach: float = 0.995
    """Largest hip-target distance as a fraction of the straight leg [-]."""
    min_reach: float = 0.3
    """Smallest hip-target distance as a fraction of the straight leg [-]."""
    dt: float = 1e-3
    """Look-ahead for the desired joint velocities [s]."""
    max_rate: float = 5.0
    """Bound of each desired joint velocity [rad/s]."""
    start_phase: float = 0.0
    """IK drives the swing leg from this phase on (before it, the reference's targets) [-]."""


def two_link_ik(
    hip: np.ndarray, target: np.ndarray, normal: np.ndarray, thigh: np.ndarray, shank: np.ndarray, min_reach: float, max_reach: float
) -> tuple[np.ndarray, float]:
    """Thigh world rotation and knee angle (about the thigh y axis) putting the ankle at ``target``.

    ``thigh`` = hip-to-knee and ``shank`` = knee-to-ankle vectors in their body frames
    (zero pose: y components zero). Returns (R_W_thigh, knee angle).
    """
    L1 = math.sqrt(float(thigh @ thigh))
    L2 = math.sqrt(float(shank @ shank))
    r_vec = target - hip
    r = math.sqrt(float(r_vec @ r_vec))
    d = r_vec / r if r > 1e-9 else np.array([0.0, 0.0, -1.0])
    r = clamp(r, max(min_reach * (L1 + L2), abs(L1 - L2) + 1e-6), max_reach * (L1 + L2))
    # Knee: |t + Ry(theta) s| = r with t = thigh, s = shank (both in the sagittal x-z plane).
    # |t + Ry s|^2 = L1^2 + L2^2 + 2 L1 L2 cos(theta - delta)  (t along -z).
    delta = math.atan2(shank[0], -shank[2]) - math.atan2(thigh[0], -thigh[2])
    c = clamp((r * r - L1 * L1 - L2 * L2) / (2 * L1 * L2), -1.0, 1.0)
    knee = float(delta + math.acos(c))
    ck, sk_ = math.cos(knee), math.sin(knee)
    Ry = np.array([[ck, 0.0, sk_], [0.0, 1.0, 0.0], [-sk_, 0.0, ck]])
    a = thigh + Ry @ shank  # hip-to-ankle in the thigh frame (y = 0)
    a_hat = np.array([a[0], a[2]]) / math.hypot(a[0], a[2])
    n = normal - float(normal @ d) * d
    n /= math.sqrt(float(n @ n))
    q = cross(n, d)
    e1 = a_hat[0] * d + a_hat[1] * q
    e3 = a_hat[1] * d - a_hat[0] * q
    return np.column_stack([e1, n, e3]), knee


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

    def __init__(self, plant, model, config: SwingIk) -> None:
        super().__init__()
        sk = self.skeleton = Skeleton(plant, model)
        self._cfg = config
        self._hips = (sk.j("l_hip"), sk.j("r_hip"))
        knee, ankle = sk.j("l_knee"), sk.j("l_ankle")
        hip = self._hips[0]
        self._thigh = sk.pos_in_parent[knee] - sk.pos_in_child[hip]
        self._shank = sk.pos_in_parent[ankle] - sk.pos_in_child[knee]
        self._F = sk.R_PF[self._hips[0]]
        self._hip_q = [np.flatnonzero(sk.dof_joint == h) for h in self._hips]
        self._knee_q = [np.flatnonzero(sk.dof_joint == sk.j(n))[0] for n in ("l_knee", "r_knee")]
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

    def solve(self, R_pelvis: np.ndarray, hip_world: np.ndarray, target: np.ndarray, side: int) -> tuple[np.ndarray, float, np.ndarray]:
        """Hip joint coordinates (clamped), knee angle and the thigh's relative rotation."""
        cfg, sk = self._cfg, self.skeleton
        R_thigh, knee = two_link_ik(hip_world, target, R_pelvis[:, 1], self._thigh, self._shank, cfg.min_reach, cfg.max_reach)
        R_rel = R_pelvis.T @ R_thigh
        rpy = matrix_to_rpy((self._F.T @ R_rel @ self._F)[None])[0]
        qs = self._hip_q[side]
        rpy = clip(rpy, sk.lower[qs], sk.upper[qs])
        kq = self._knee_q[side]
        knee = clamp(knee, sk.lower[kq], sk.upper[kq])
        return rpy, knee, R_rel

    def evaluate(self, sensors: np.ndarray, gait_phase: np.ndarray, foot_target: np.ndarray) -> np.ndarray:
        sk, cfg = self.skeleton, self._cfg
        out = np.zeros(SWING_LEG_TARGET_SIZE)
        if gait_phase[1] < cfg.start_phase:
            return out
        sv = self._sl.unpack(sensors)
        swing = 1 - round(gait_phase[0])
        hip_j = self._hips[swing]
        pelvis = sk.root_body
        R_p = sv.R[pelvis]
        hip_world = sv.p[pelvis] + R_p @ sk.pos_in_parent[hip_j]
        rpy, knee, R_rel = self.solve(R_p, hip_world, foot_target[:3], swing)
        # Desired velocities: the target moved by its velocity relative to the hip.
        hip_velocity = sv.v[pelvis] + cross(sv.w[pelvis], R_p @ sk.pos_in_parent[hip_j])
        ahead = foot_target[:3] + (foot_target[3:] - hip_velocity) * cfg.dt
        _, knee2, R_rel2 = self.solve(R_p, hip_world, ahead, swing)
        w_rel_parent = rotation_log((R_rel2 @ R_rel.T)[None])[0] / cfg.dt
        w_F = clip(self._F.T @ w_rel_parent, -cfg.max_rate, cfg.max_rate)
        out[0] = 1.0
        out[1:4] = rpy
        out[4] = knee
        out[5:8] = w_F
        out[8] = clamp((knee2 - knee) / cfg.dt, -cfg.max_rate, cfg.max_rate)
        return out

    def _calc(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(self.evaluate(self._sensors.Eval(context), self._phase.Eval(context), self._target.Eval(context)))


def make_swing_ik(config: SwingIk, ctx: BuildContext) -> SwingIkSystem:
    return SwingIkSystem(ctx.plant, ctx.model, config)


REGISTRY.add(SwingIk, make_swing_ik)
