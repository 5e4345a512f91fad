"""``!GravityCompensator``: joint torques J^T(-m_i g) that cancel the bodies' weights (Coros 2010).

For every compensated body i a virtual upward force F_i = m_i g z is applied at its
COM and realised by the joints on the chain from the *support body* to body i: a
joint j whose child side holds i gets tau_j = (p_i - p_j) x F_i (the usual J^T F);
a joint of the stance leg between the support body and the pelvis (i on its parent
side) gets the opposite, -(p_i - p_j) x F_i. Torques act on the joint's child.

``stance_chain`` picks the support body, i.e. how far down the stance leg the
weights are carried:
- ``hip`` (default, as Cartwheel-3d's IKVMC controller): the stance thigh. Upper
  body and swing leg are compensated up to the pelvis and the stance hip carries it
  all; the stance knee and ankle get nothing (the stance leg's PD and the virtual
  force hold the body up there).
- ``knee``: the stance shank (stance knee carries too; the thigh is compensated).
- ``ankle``: the stance foot (the whole body's weight through the stance ankle).
- ``none``: chains end at the pelvis; the stance hip gets nothing.
Bodies of the stance leg below the support body are never compensated; the pelvis
is compensated only when ``include_root`` (Cartwheel does not).

Per step this is three small matrix products over precomputed +-1 chain matrices.
Output ``compensation_torque`` (generalized forces, size nv).
"""

import dataclasses

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import GRAVITY, Skeleton, cross
from hydrowalk.errors import ConfigError
from hydrowalk.registry import REGISTRY

STANCE_CHAINS = ("none", "hip", "knee", "ankle")


@dataclasses.dataclass
class GravityCompensator:
    """Torques that cancel gravity on each body through the chain to the stance leg."""

    stance_chain: str = "hip"
    """How far down the stance leg the weights are carried: none, hip, knee, ankle. Default hip."""
    include_root: bool = False
    """Also compensate the pelvis's own weight (through the stance leg). Default false."""
    gain: float = 1.0
    """Fraction of the weights compensated [-]. Default 1."""


def chain_matrices(sk: Skeleton, stance_chain: str, include_root: bool) -> np.ndarray:
    """(2, n_joints, n_bodies) coefficients c in {-1, 0, 1}: tau_j = sum_i c_ji (p_i - p_j) x F_i."""
    level = STANCE_CHAINS.index(stance_chain)
    out = np.zeros((2, sk.n_joints, sk.n_bodies))
    for stance, side in enumerate(("l", "r")):
        leg = [sk.j(f"{side}_hip"), sk.j(f"{side}_knee"), sk.j(f"{side}_ankle")]
        up = leg[:level]  # stance-leg joints between the support body and the pelvis
        stance_leg = sk.subtree[leg[0]]
        # Bodies below the support body (not compensated): below the hip, knee, ankle, or foot + toes.
        below = sk.subtree[leg[level]] if level < 3 else sk.subtree[leg[2]]
        bodies = ~below
        bodies[sk.root_body] = include_root
        for j in range(sk.n_joints):
            if j in up:
                out[stance, j] = -(bodies & ~sk.subtree[j]).astype(float)
            elif stance_leg[sk.child[j]]:
                out[stance, j] = 0.0
            else:
                out[stance, j] = bodies & sk.subtree[j]
    return out


class GravityCompensatorSystem(LeafSystem):
    """Gravity compensation torques.

    .. pydrake_system::

        name: GravityCompensator
        input_ports:
        - sensors
        - gait_phase
        output_ports:
        - compensation_torque
    """

    def __init__(self, plant, model, config: GravityCompensator, skeleton: Skeleton | None = None) -> None:
        super().__init__()
        sk = self.skeleton = skeleton or Skeleton(plant, model)
        self._C = chain_matrices(sk, config.stance_chain, config.include_root)
        self._F = np.zeros((sk.n_bodies, 3))
        self._F[:, 2] = sk.masses * GRAVITY * config.gain
        self._sl = SensorLayout(sk.n_bodies)
        self._sensors = self.DeclareVectorInputPort("sensors", self._sl.size)
        self._phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
        self.DeclareVectorOutputPort(
            "compensation_torque", sk.nv, self._calc, prerequisites_of_calc={self._sensors.ticket(), self._phase.ticket()}
        )

    def joint_torques(self, R: np.ndarray, p: np.ndarray, stance: int) -> np.ndarray:
        """World joint torques (n_joints, 3) for body rotations R and COM positions p."""
        sk, C, F = self.skeleton, self._C[stance], self._F
        pj = sk.joint_positions_world(R, p)
        A = C @ cross(p, F)
        B = C @ F
        return A - cross(pj, B)

    def _calc(self, context: Context, output: BasicVector) -> None:
        sv = self._sl.unpack(self._sensors.Eval(context))
        stance = round(self._phase.Eval(context)[0])
        tau = self.joint_torques(sv.R, sv.p, stance)
        out = np.zeros(self.skeleton.nv)
        out[6:] = self.skeleton.torque_to_generalized(sv.R, tau)
        output.SetFromVector(out)


def make_gravity_compensator(config: GravityCompensator, ctx: BuildContext) -> GravityCompensatorSystem:
    if config.stance_chain not in STANCE_CHAINS:
        raise ConfigError(f"{ctx.source}: blocks.{ctx.slot}.stance_chain: {config.stance_chain!r}; allowed: {', '.join(STANCE_CHAINS)}")
    return GravityCompensatorSystem(ctx.plant, ctx.model, config, skeleton=ctx.skeleton)


REGISTRY.add(GravityCompensator, make_gravity_compensator)
