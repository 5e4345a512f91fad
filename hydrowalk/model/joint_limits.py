"""``!JointLimits``: the character's ball and universal joint limits as stiff one-sided springs.

Drake's SAP-family solvers accept position limits only on 1-DOF joints, so the plant holds the
hinges' limits and nothing holds the others: a stance foot spinning on the floor can twist a hip
far past its range, and legs that spin the pelvis can twist it 90 degrees under the torso, where
the back's ball joint reaches its singular pitch (docs/MODEL.md#joint-limits). This block applies,
at every plant step, a restoring generalized force to each coordinate of these joints that is
past its limit in the character file: for a penetration d and coordinate rate qd,
f = -(k d + c qd), kept only while it pushes back in. A ball joint's q = (roll, pitch, yaw) is
Drake's ``BallRpyJoint``, whose velocities are the child's angular velocity in the joint's parent
frame; the coordinate force maps onto them as tau = N(q)^T f with qd = N(q) v (the power is the
same in both), so the force does no work along coordinates that are inside their limits.
Inside every limit the output is exactly zero, so a walk that never reaches a limit is unchanged
bit for bit.
"""

import dataclasses
import math

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk._jit import njit
from hydrowalk.buffers import zeroed
from hydrowalk.build_context import BuildContext
from hydrowalk.errors import ConfigError
from hydrowalk.model.plant import CharacterModel
from hydrowalk.model.poses import pose_positions
from hydrowalk.registry import REGISTRY

LIMITED_TYPES = ("ball", "universal")


@dataclasses.dataclass
class JointLimits:
    """The character's ball and universal joint limits as stiff one-sided springs."""

    stiffness: float = 1000.0
    """Restoring torque per radian past a limit [N m/rad]. Default 1000 (100 N m at 0.1 rad past)."""
    damping: float = 10.0
    """Restoring torque per rad/s of a coordinate moving further past its limit [N m s/rad]. Default 10."""
    stability_limit: float = 0.4
    """Per coordinate, stiffness capped at this fraction of I / dt^2 and damping at this fraction of
    I / dt (I its effective inertia in the standing pose, dt the plant's step; the force is
    explicit) [-]; 0 disables the cap. Default 0.4."""
    joints: list[str] = dataclasses.field(default_factory=list)
    """Ball and universal joints to limit, by name. Default empty: all of them."""


@njit
def limit_forces(
    q: np.ndarray,
    v: np.ndarray,
    ball_q: np.ndarray,
    ball_v: np.ndarray,
    ball_lower: np.ndarray,
    ball_upper: np.ndarray,
    flat_q: np.ndarray,
    flat_v: np.ndarray,
    flat_lower: np.ndarray,
    flat_upper: np.ndarray,
    ball_stiffness: np.ndarray,
    ball_damping: np.ndarray,
    flat_stiffness: np.ndarray,
    flat_damping: np.ndarray,
    out: np.ndarray,
) -> None:
    """Add the limit forces to ``out`` (size nv): ball joints by their rpy rates, the rest (universal
    joints, whose velocities are their coordinates' rates) per coordinate."""
    f = np.zeros(3)
    for b in range(ball_q.shape[0]):
        i, j = ball_q[b], ball_v[b]
        pitch, yaw = q[i + 1], q[i + 2]  # the rates do not depend on the roll
        cp, sp, cy, sy = math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
        wx, wy, wz = v[j], v[j + 1], v[j + 2]
        a = (cy * wx + sy * wy) / cp
        rates = (a, -sy * wx + cy * wy, wz + sp * a)
        active = False
        for c in range(3):
            f[c] = 0.0
            k, d = ball_stiffness[b, c], ball_damping[b, c]
            if q[i + c] > ball_upper[b, c]:
                f[c] = min(0.0, -k * (q[i + c] - ball_upper[b, c]) - d * rates[c])
            elif q[i + c] < ball_lower[b, c]:
                f[c] = max(0.0, -k * (q[i + c] - ball_lower[b, c]) - d * rates[c])
            active = active or f[c] != 0.0
        if active:
            out[j] += cy / cp * f[0] - sy * f[1] + sp * cy / cp * f[2]
            out[j + 1] += sy / cp * f[0] + cy * f[1] + sp * sy / cp * f[2]
            out[j + 2] += f[2]
    for n in range(flat_q.shape[0]):
        i, j = flat_q[n], flat_v[n]
        k, d = flat_stiffness[n], flat_damping[n]
        if q[i] > flat_upper[n]:
            out[j] += min(0.0, -k * (q[i] - flat_upper[n]) - d * v[j])
        elif q[i] < flat_lower[n]:
            out[j] += max(0.0, -k * (q[i] - flat_lower[n]) - d * v[j])


class JointLimitsSystem(LeafSystem):
    """Restoring generalized forces past the ball and universal joints' limits.

    .. pydrake_system::

        name: JointLimits
        input_ports:
        - state
        output_ports:
        - joint_limit_generalized_force
    """

    def __init__(self, plant, model: CharacterModel, config: JointLimits) -> None:
        super().__init__()
        self._nq, self._nv = plant.num_positions(), plant.num_velocities()
        names = set(config.joints)
        joints = [j for j in model.spec.joints if j.type in LIMITED_TYPES and (not names or j.name in names)]
        balls = [j for j in joints if j.type == "ball"]
        flats = [j for j in joints if j.type != "ball"]
        self._ball_q = np.array([model.position_slice(j.name).start for j in balls], dtype=np.int64)
        self._ball_v = np.array([model.velocity_slice(j.name).start for j in balls], dtype=np.int64)
        self._ball_lower = np.array([j.lower for j in balls], dtype=float).reshape(-1, 3)
        self._ball_upper = np.array([j.upper for j in balls], dtype=float).reshape(-1, 3)
        self._flat_q = np.array([model.position_slice(j.name).start + c for j in flats for c in range(j.num_dofs)], dtype=np.int64)
        self._flat_v = np.array([model.velocity_slice(j.name).start + c for j in flats for c in range(j.num_dofs)], dtype=np.int64)
        self._flat_lower = np.array([lo for j in flats for lo in j.lower], dtype=float)
        self._flat_upper = np.array([hi for j in flats for hi in j.upper], dtype=float)
        k, d = _capped_gains(plant, model, config)
        ball_v = (self._ball_v[:, None] + np.arange(3)).reshape(-1)
        self._ball_stiffness, self._ball_damping = k[ball_v].reshape(-1, 3), d[ball_v].reshape(-1, 3)
        self._flat_stiffness, self._flat_damping = k[self._flat_v], d[self._flat_v]
        self._state = self.DeclareVectorInputPort("state", self._nq + self._nv)
        self.DeclareVectorOutputPort(
            "joint_limit_generalized_force", self._nv, self._calc, prerequisites_of_calc={self._state.ticket()}
        )

    def forces(self, q: np.ndarray, v: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """The generalized forces (size nv) at positions ``q`` and velocities ``v``, into ``out`` when given (zeroed here)."""
        out = zeroed(out, self._nv)
        limit_forces(
            q, v, self._ball_q, self._ball_v, self._ball_lower, self._ball_upper,
            self._flat_q, self._flat_v, self._flat_lower, self._flat_upper,
            self._ball_stiffness, self._ball_damping, self._flat_stiffness, self._flat_damping, out,
        )
        return out

    def _calc(self, context: Context, output: BasicVector) -> None:
        x = self._state.Eval(context)
        self.forces(x[: self._nq], x[self._nq :], output.get_mutable_value())


def _capped_gains(plant, model: CharacterModel, config: JointLimits) -> tuple[np.ndarray, np.ndarray]:
    """Per-velocity stiffness and damping [N m/rad, N m s/rad], capped as ``stability_limit`` says."""
    nv = plant.num_velocities()
    k, d = np.full(nv, float(config.stiffness)), np.full(nv, float(config.damping))
    dt = plant.time_step()
    if config.stability_limit > 0 and dt > 0:
        context = plant.CreateDefaultContext()
        plant.SetPositions(context, model.instance, pose_positions(plant, model, "standing"))  # balls keep theirs
        inertia = 1.0 / np.diag(np.linalg.inv(plant.CalcMassMatrix(context)))
        k = np.minimum(k, config.stability_limit * inertia / dt**2)
        d = np.minimum(d, config.stability_limit * inertia / dt)
    return k, d


def make_joint_limits(config: JointLimits, ctx: BuildContext) -> JointLimitsSystem:
    where = f"{ctx.source}: blocks.{ctx.slot}"
    for key in ("stiffness", "damping", "stability_limit"):
        value = getattr(config, key)
        if not (math.isfinite(value) and value >= 0.0):
            raise ConfigError(f"{where}.{key}: {value!r}; allowed: a finite number >= 0")
    allowed = [j.name for j in ctx.model.spec.joints if j.type in LIMITED_TYPES]
    for name in config.joints:
        if name not in allowed:
            raise ConfigError(f"{where}.joints: {name!r}; allowed: {', '.join(allowed)}")
    return JointLimitsSystem(ctx.plant, ctx.model, config)


REGISTRY.add(JointLimits, make_joint_limits)
