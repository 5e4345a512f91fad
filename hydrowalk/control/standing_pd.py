"""``!StandingPd``: hold a named pose with joint PD and torque limits."""

import dataclasses

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk.build_context import BuildContext
from hydrowalk.control.rotations import rotation_log, rpy_to_matrix
from hydrowalk.errors import ConfigError
from hydrowalk.model.plant import CharacterModel
from hydrowalk.model.poses import POSES, pose_positions
from hydrowalk.registry import REGISTRY

DEFAULT_GAINS: dict[str, list[float]] = {
    "pelvis_torso": [500.0, 50.0],
    "torso_head": [200.0, 20.0],
    "shoulder": [100.0, 10.0],
    "elbow": [30.0, 3.0],
    "hip": [1000.0, 100.0],
    "knee": [1000.0, 100.0],
    # Two ankles must out-stiffen the whole body's gravity toppling stiffness
    # (m g h ~ 720 N m/rad) by a wide margin; kd stays small so a lifted foot
    # (about 0.01 kg m^2 about the ankle) remains stable at dt 5e-4.
    "ankle": [2000.0, 8.0],
    "toe": [50.0, 0.5],
}


@dataclasses.dataclass
class StandingPd:
    """Hold a named pose with joint-space PD and the character's torque limits."""

    pose: str = "standing"
    """Pose to hold (hydrowalk.model.poses): standing. Default standing."""
    gains: dict[str, list[float]] = dataclasses.field(default_factory=lambda: {k: list(v) for k, v in DEFAULT_GAINS.items()})
    """[kp, kd] per joint, keyed by joint name or by name without the l_/r_ side [N m/rad, N m s/rad].
    Default pelvis_torso [500, 50], torso_head [200, 20], shoulder [100, 10], elbow [30, 3], hip [1000, 100], knee [1000, 100], ankle [2000, 8], toe [50, 0.5]."""
    stability_limit: float = 0.4
    """Explicit PD is stable while kd dt / I and kp dt^2 / I stay below about 0.5, I the DOF's
    effective inertia 1 / (M^-1)_ii in the pose (floating base free, no contact): each DOF's
    gains are capped at this fraction [-]; 0 disables the cap. Default 0.4."""


class JointPd:
    """Joint-space PD towards a pose of the character, clamped to the effort limits: the
    gains and index arrays of ``!StandingPd``, without ports, so a start or pose block can
    drive it towards moving targets.

    Ball joints use the rotation error log(R_target R^T) in the joint frame and the
    relative angular velocity (Drake's BallRpyJoint velocities); 1- and 2-DOF joints
    a plain per-coordinate PD.
    """

    def __init__(self, plant, model: CharacterModel, config: StandingPd, where: str = "StandingPd") -> None:
        if config.pose not in POSES:
            raise ConfigError(f"{where}.pose: {config.pose!r}; allowed: {', '.join(POSES)}")
        self._nv = plant.num_velocities()
        known = {spec.name for spec in model.spec.joints} | {spec.name.removeprefix("l_").removeprefix("r_") for spec in model.spec.joints}
        for key, kp_kd in config.gains.items():
            if key not in known:
                raise ConfigError(f"{where}.gains.{key}: no such joint; allowed: {', '.join(sorted(known))}")
            if len(kp_kd) != 2 or not all(np.isfinite(kp_kd)) or min(kp_kd) < 0:
                raise ConfigError(f"{where}.gains.{key}: {kp_kd!r} must be [kp, kd], finite and both >= 0")
        q_target = pose_positions(plant, model, config.pose)
        ball_q, ball_v, scalar_q, scalar_v = [], [], [], []
        ball_gains, scalar_gains = [], []
        for spec in model.spec.joints:
            key = spec.name if spec.name in config.gains else spec.name.removeprefix("l_").removeprefix("r_")
            if key not in config.gains:
                raise ConfigError(f"{where}.gains: no gains for joint {spec.name!r}; give [kp, kd] under {spec.name!r} or {key!r}")
            kp_kd = config.gains[key]
            if len(kp_kd) != 2 or min(kp_kd) < 0:
                raise ConfigError(f"{where}.gains.{key}: {kp_kd!r} must be [kp, kd] with both >= 0")
            qs, vs = model.position_slice(spec.name), model.velocity_slice(spec.name)
            if spec.type == "ball":
                ball_q.append(list(range(qs.start, qs.stop)))
                ball_v.append(list(range(vs.start, vs.stop)))
                ball_gains.append(kp_kd)
            else:
                scalar_q.extend(range(qs.start, qs.stop))
                scalar_v.extend(range(vs.start, vs.stop))
                scalar_gains.extend([kp_kd] * (qs.stop - qs.start))
        self._ball_q = np.array(ball_q, dtype=int)
        self._ball_v = np.array(ball_v, dtype=int)
        self._scalar_q = np.array(scalar_q, dtype=int)
        self._scalar_v = np.array(scalar_v, dtype=int)
        kp = np.zeros(self._nv)
        kd = np.zeros(self._nv)
        bv, sv = np.array(ball_v, dtype=int).reshape(-1, 3), np.array(scalar_v, dtype=int)
        kp[bv], kd[bv] = np.array(ball_gains, float).reshape(-1, 1, 2)[..., 0], np.array(ball_gains, float).reshape(-1, 1, 2)[..., 1]
        kp[sv], kd[sv] = np.array(scalar_gains, float).reshape(-1, 2)[:, 0], np.array(scalar_gains, float).reshape(-1, 2)[:, 1]
        if config.stability_limit > 0 and plant.time_step() > 0:
            kp, kd = _stability_capped(plant, q_target, kp, kd, config.stability_limit)
        self._ball_kp, self._ball_kd = kp[bv], kd[bv]
        self._scalar_kp, self._scalar_kd = kp[sv], kd[sv]
        self.kp, self.kd = kp, kd
        self.R_target, self.scalar_target = self.targets(q_target)
        self._limits = model.effort_limits(self._nv)

    def split(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(ball joints' rpy (n, 3), the other joints' coordinates) of generalized positions q."""
        return q[self._ball_q], q[self._scalar_q]

    def targets(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(ball-joint rotations, scalar targets) that hold generalized positions q."""
        ball, scalar = self.split(q)
        return (rpy_to_matrix(ball) if len(ball) else np.zeros((0, 3, 3))), scalar

    def torque(self, q: np.ndarray, v: np.ndarray, R_target: np.ndarray, scalar_target: np.ndarray) -> np.ndarray:
        """Clamped PD generalized forces towards ball-joint rotations R_target and scalar targets."""
        tau = np.zeros(self._nv)
        if len(self._ball_q):
            R = rpy_to_matrix(q[self._ball_q])
            error = rotation_log(R_target @ np.transpose(R, (0, 2, 1)))
            tau[self._ball_v] = self._ball_kp * error - self._ball_kd * v[self._ball_v]
        tau[self._scalar_v] = self._scalar_kp * (scalar_target - q[self._scalar_q]) - self._scalar_kd * v[self._scalar_v]
        return np.clip(tau, -self._limits, self._limits)


class StandingPdController(LeafSystem):
    """Joint PD towards a fixed pose (``JointPd``), clamped to the effort limits.

    .. pydrake_system::

        name: StandingPdController
        input_ports:
        - state
        output_ports:
        - applied_generalized_force
    """

    def __init__(self, plant, model: CharacterModel, config: StandingPd, where: str = "StandingPd") -> None:
        super().__init__()
        self.pd = JointPd(plant, model, config, where)
        self.kp, self.kd = self.pd.kp, self.pd.kd
        self._nq = plant.num_positions()
        nv = plant.num_velocities()
        self._state = self.DeclareVectorInputPort("state", self._nq + nv)
        self.DeclareVectorOutputPort("applied_generalized_force", nv, self._calc, prerequisites_of_calc={self._state.ticket()})

    def _calc(self, context: Context, output: BasicVector) -> None:
        x = self._state.Eval(context)
        output.SetFromVector(self.pd.torque(x[: self._nq], x[self._nq :], self.pd.R_target, self.pd.scalar_target))


def _stability_capped(plant, q: np.ndarray, kp: np.ndarray, kd: np.ndarray, fraction: float) -> tuple[np.ndarray, np.ndarray]:
    """Cap per-DOF gains so kd dt / I and kp dt^2 / I stay below ``fraction``."""
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q if q.size == plant.num_positions() else np.concatenate([q, plant.GetPositions(context)[q.size :]]))
    inertia = 1.0 / np.diag(np.linalg.inv(plant.CalcMassMatrix(context)))
    dt = plant.time_step()
    return np.minimum(kp, fraction * inertia / dt**2), np.minimum(kd, fraction * inertia / dt)


def make_standing_pd(config: StandingPd, ctx: BuildContext) -> StandingPdController:
    return StandingPdController(ctx.plant, ctx.model, config, f"{ctx.source}: blocks.{ctx.slot}")


REGISTRY.add(StandingPd, make_standing_pd)
