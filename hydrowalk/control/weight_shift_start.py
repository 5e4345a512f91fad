"""``!WeightShiftStart``: gait initiation from standing still.

The walking controller's blocks assume single support: the swing leg tracks its swing
targets, the stance hip makes up the pelvis torque, the virtual force acts through the
stance leg. From standing (both feet flat, no velocity) they fight each other
(docs/CONTROL.md, "Start state"). This block owns the double-support phase before the
first step instead:

1. From t = 0 a joint-space PD (``!StandingPd``'s gains and stability cap) moves the
   character from its standing pose to a weight-shifted one, with a smooth ramp over
   ``shift_time``: both feet stay where they are, the pelvis stays upright, and the
   centre of mass moves ``weight_share`` of the way from between the feet to above the
   first stance foot and ``forward_shift`` forward. The shifted poses (one per stance
   side) are solved once, at build time, by inverse kinematics on a private plant.
2. It holds the shifted pose for ``hold_time``.
3. Over ``blend_time`` its ``start_weight`` goes from 1 to 0: the torque limiter blends
   its torque out and the walking controller's in, and ``!GaitPhase`` starts the step
   clock (phase ``start_phase`` of stance ``start_stance``) as soon as the weight drops
   below 1, so the swing foot lifts off the unloaded side.

The stance side is read from ``gait_phase`` (held during the start), so the start
follows ``!GaitPhase {start_stance}`` without repeating it.

.. pydrake_system::

    name: WeightShiftStart
    input_ports:
    - state
    - gait_phase
    output_ports:
    - start_torque
    - start_weight
"""

import dataclasses

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.multibody.plant import MultibodyPlant
from pydrake.solvers import Solve
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.rotations import rpy_to_matrix
from hydrowalk.control.standing_pd import DEFAULT_GAINS, JointPd, StandingPd
from hydrowalk.errors import ConfigError
from hydrowalk.model.plant import CharacterModel, add_character
from hydrowalk.model.poses import pose_positions
from hydrowalk.registry import REGISTRY


@dataclasses.dataclass
class WeightShiftStart:
    """Start walking from standing: shift the weight over the first stance foot, then hand over."""

    shift_time: float = 0.6
    """Duration of the weight shift (a smoothstep from the standing pose) [s]. Default 0.6."""
    hold_time: float = 0.0
    """Time the shifted pose is held before the hand-over [s]. Default 0."""
    blend_time: float = 0.1
    """Duration of the hand-over blend to the walking controller [s]. Default 0.1."""
    weight_share: float = 0.5
    """Lateral position of the centre of mass at the hand-over: 0 between the feet, 1 above
    the stance foot [-]. Default 0.5."""
    forward_shift: float = 0.03
    """Forward move of the centre of mass during the shift [m]. Default 0.03."""
    pose: str = "standing"
    """Pose the shift starts from (hydrowalk.model.poses); the run should start in it. Default standing."""
    gains: dict[str, list[float]] = dataclasses.field(default_factory=lambda: {k: list(v) for k, v in DEFAULT_GAINS.items()})
    """[kp, kd] per joint, as ``!StandingPd`` [N m/rad, N m s/rad]. Default pelvis_torso [500, 50], torso_head [200, 20], shoulder [100, 10], elbow [30, 3], hip [1000, 100], knee [1000, 100], ankle [2000, 8], toe [50, 0.5]."""
    stability_limit: float = 0.4
    """Per-DOF gain cap, as ``!StandingPd`` [-]. Default 0.4."""

    @property
    def handover_time(self) -> float:
        """Time at which the walking controller starts taking over [s]."""
        return self.shift_time + self.hold_time


@dataclasses.dataclass(frozen=True)
class ShiftedPose:
    q: np.ndarray
    """Generalized positions of the character (floating base included)."""
    com_share: float
    """Achieved lateral COM position: 0 between the feet, 1 above the stance foot."""
    com_forward: float
    """Achieved forward COM move [m]."""


def weight_shifted_pose(
    model: CharacterModel, pose: str, stance: int, share: float, forward: float, where: str = "!WeightShiftStart"
) -> ShiftedPose:
    """Feet and pelvis orientation as in ``pose``, the COM moved ``share`` of the way over
    the ``stance`` foot (0 left, 1 right) and ``forward`` ahead: inverse kinematics on a
    private plant (two solves: the COM follows the pelvis with a gain below one)."""
    plant = MultibodyPlant(0.0)
    private = add_character(plant, model.spec)
    plant.Finalize()
    q0 = pose_positions(plant, private, pose)
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, q0)
    feet = [private.bodies["l_foot"], private.bodies["r_foot"]]
    pelvis = private.root
    X_feet = [plant.EvalBodyPoseInWorld(ctx, f) for f in feet]
    X_pelvis = plant.EvalBodyPoseInWorld(ctx, pelvis)
    com0 = plant.CalcCenterOfMassPositionInWorld(ctx, [private.instance])
    mid = 0.5 * (X_feet[0].translation()[1] + X_feet[1].translation()[1])
    goal = np.array([forward, share * (X_feet[stance].translation()[1] - mid) + (mid - com0[1])])

    def solve(shift: np.ndarray) -> np.ndarray:
        ik = InverseKinematics(plant, with_joint_limits=False)
        world = plant.world_frame()
        for f, X in zip(feet, X_feet, strict=True):
            ik.AddPositionConstraint(f.body_frame(), np.zeros(3), world, X.translation() - 5e-4, X.translation() + 5e-4)
            ik.AddOrientationConstraint(f.body_frame(), X.rotation().inverse(), world, RigidTransform().rotation(), 1e-3)
        ik.AddOrientationConstraint(pelvis.body_frame(), X_pelvis.rotation().inverse(), world, RigidTransform().rotation(), 1e-3)
        p = X_pelvis.translation() + np.array([shift[0], shift[1], 0.0])
        slack = np.array([1e-4, 1e-4, 0.05])  # height free
        ik.AddPositionConstraint(pelvis.body_frame(), np.zeros(3), world, p - slack, p + slack)
        q = ik.q()
        ik.prog().AddQuadraticErrorCost(np.eye(len(q0) - 7), q0[7:], q[7:])
        result = Solve(ik.prog(), q0)
        if not result.is_success():
            raise ConfigError(
                f"{where}.weight_share: {share}: no pose puts the centre of mass that far over the stance foot with both feet in place; lower it"
            )
        return result.GetSolution(q)

    def com_of(q: np.ndarray) -> np.ndarray:
        plant.SetPositions(ctx, q)
        return plant.CalcCenterOfMassPositionInWorld(ctx, [private.instance]) - com0

    # The COM moves less than the pelvis (the legs lag): one secant correction of the shift.
    q = solve(goal)
    moved = com_of(q)[:2]
    gain = np.ones(2)
    big = np.abs(goal) > 1e-6
    gain[big] = moved[big] / goal[big]
    q = solve(goal / np.clip(gain, 0.3, 1.5))
    moved = com_of(q)
    half = X_feet[stance].translation()[1] - mid
    return ShiftedPose(q, float((moved[1] + com0[1] - mid) / half), float(moved[0]))


class WeightShiftStartSystem(LeafSystem):
    """Joint PD along the weight shift, and the hand-over weight (see the module docstring)."""

    def __init__(self, plant, model: CharacterModel, config: WeightShiftStart, where: str) -> None:
        super().__init__()
        for key in ("shift_time", "hold_time", "blend_time"):
            value = getattr(config, key)
            if not np.isfinite(value) or value < 0 or (key != "hold_time" and value == 0):
                raise ConfigError(
                    f"{where}.{key}: {value!r}; allowed: a finite time > 0 s" + (" (>= 0 for hold_time)" if key == "hold_time" else "")
                )
        if not 0.0 <= config.weight_share <= 1.0:
            raise ConfigError(f"{where}.weight_share: {config.weight_share!r}; allowed: 0 (between the feet) to 1 (above the stance foot)")
        if not np.isfinite(config.forward_shift) or abs(config.forward_shift) > 0.1:
            raise ConfigError(f"{where}.forward_shift: {config.forward_shift!r}; allowed: -0.1 to 0.1 m")
        self._cfg = config
        # The PD core and its capped gains are !StandingPd's, built on the standing pose.
        self._pd = JointPd(plant, model, StandingPd(config.pose, config.gains, config.stability_limit), where)
        self._nq = plant.num_positions()
        q_stand = pose_positions(plant, model, config.pose)
        self.shifted = [weight_shifted_pose(model, config.pose, side, config.weight_share, config.forward_shift, where) for side in (0, 1)]
        self._ball_from, self._scalar_from = self._pd.split(q_stand)
        self._to = [self._pd.split(self._padded(s.q, q_stand)) for s in self.shifted]
        self._state = self.DeclareVectorInputPort("state", plant.num_positions() + plant.num_velocities())
        self._phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
        self.DeclareVectorOutputPort(
            "start_torque",
            plant.num_velocities(),
            self._calc_torque,
            prerequisites_of_calc={self._state.ticket(), self._phase.ticket(), self.time_ticket()},
        )
        self.DeclareVectorOutputPort("start_weight", 1, self._calc_weight, prerequisites_of_calc={self.time_ticket()})

    @staticmethod
    def _padded(q_char: np.ndarray, q_full: np.ndarray) -> np.ndarray:
        q = q_full.copy()
        q[: q_char.size] = q_char
        return q

    def ramp(self, t: float) -> float:
        """Progress of the shift at time t: a smoothstep from 0 to 1 over shift_time."""
        s = min(max(t / self._cfg.shift_time, 0.0), 1.0)
        return s * s * (3.0 - 2.0 * s)

    def weight(self, t: float) -> float:
        """1 until the hand-over, then linearly to 0 over blend_time."""
        c = self._cfg
        return min(max(1.0 - (t - c.handover_time) / c.blend_time, 0.0), 1.0)

    def _calc_weight(self, context: Context, output: BasicVector) -> None:
        output.SetAtIndex(0, self.weight(context.get_time()))

    def _calc_torque(self, context: Context, output: BasicVector) -> None:
        t = context.get_time()
        if self.weight(t) <= 0.0:
            output.SetFromVector(np.zeros(output.size()))
            return
        side = round(float(self._phase.Eval(context)[0]))
        ball_to, scalar_to = self._to[side]
        s = self.ramp(t)
        # Small angles: interpolating the ball joints' rpy is as good as a slerp here.
        R_target = rpy_to_matrix(self._ball_from + s * (ball_to - self._ball_from))
        scalar = self._scalar_from + s * (scalar_to - self._scalar_from)
        x = self._state.Eval(context)
        output.SetFromVector(self._pd.torque(x[: self._nq], x[self._nq :], R_target, scalar))


def make_weight_shift_start(config: WeightShiftStart, ctx: BuildContext) -> WeightShiftStartSystem:
    return WeightShiftStartSystem(ctx.plant, ctx.model, config, f"{ctx.source}: blocks.{ctx.slot}")


REGISTRY.add(WeightShiftStart, make_weight_shift_start)
