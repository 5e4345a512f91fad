"""``!ForceFieldCompensator``: joint torques J^T(-(m_i g + F_B,i)) against gravity and buoyancy (paper 5.3).

The paper's extension of Coros 2010's gravity compensation: every body i gets the
virtual force that opposes the external force fields acting on it, its weight and the
liquid's buoyancy,

    F_i = m_i g z - rho g V_i z      (paper: F = -m g + rho V_i, its y axis pointing down)

The weight part acts at the body's COM, the buoyancy part at its centre of buoyancy
(both from the liquid block, so the torques are exact for the immersed shapes); drag is
ignored, as in the paper. Each force is realised by the joints on the chain from the
support body to body i exactly as ``!GravityCompensator`` does it (same ``stance_chain``
choices, same +-1 chain matrices): tau_j = sum_i c_ji [(p_i - p_j) x W_i - (b_i - p_j) x B_i]
with W_i = m_i g z, B_i the buoyancy force (rho g V_i z) and b_i its centre.

Without a liquid block (dry ground: the inputs ``buoyancy_force`` and ``buoyancy_center``
are unconnected) this is exactly ``!GravityCompensator``.

Output ``compensation_torque`` (generalized forces, size nv): the same port as the
baseline, so swapping the tag is the whole ablation.
"""

import dataclasses
import math

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk._jit import njit
from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.gravity_compensator import STANCE_CHAINS, chain_matrices
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import GRAVITY, Skeleton, cross, joint_positions_kernel, torque_to_generalized_kernel
from hydrowalk.errors import ConfigError
from hydrowalk.ports import ConnectedInputs
from hydrowalk.registry import REGISTRY


@dataclasses.dataclass
class ForceFieldCompensator:
    """Torques that cancel gravity and buoyancy on each body through the chain to the stance leg."""

    stance_chain: str = "hip"
    """How far down the stance leg the forces are carried: none, hip, knee, ankle. Default hip."""
    include_root: bool = False
    """Also compensate the pelvis's own weight and buoyancy (through the stance leg). Default false."""
    gain: float = 1.0
    """Fraction of the weights compensated [-]. Default 1."""
    buoyancy_gain: float = 1.0
    """Fraction of the buoyancy compensated [-]. Default 1 (0 = gravity compensation only)."""
    drag_gain: float = 0.0
    """Fraction of the liquid's drag (the liquid block's per-body drag force and its torque about the
    parent joint, this tick) compensated the same way [-]. Default 0: the paper ignores drag here;
    an extension, see docs/PAPER.md."""
    drag_bodies: str = "swing_leg"
    """Bodies whose drag is compensated (with drag_gain > 0): swing_leg or all. Default swing_leg."""
    drag_baseline: float = 0.0
    """Density x viscosity factor of the liquid whose drag the reference gaits already carry
    [kg/m^3] (water: 1000): only the share max(0, 1 - baseline / (rho mu)) of the measured drag
    is compensated (rho, mu from ``liquid_state``); 0 compensates all of it. Default 0."""
    drag_stance_yaw: float = 0.0
    """Fraction of the vertical (yaw) component of the drag compensation kept on the stance
    chain's joints [-] (docs/PARAMETERS.md). Default 0."""


class ForceFieldCompensatorSystem(ConnectedInputs, LeafSystem):
    """Gravity-and-buoyancy compensation torques.

    .. pydrake_system::

        name: ForceFieldCompensator
        input_ports:
        - sensors
        - gait_phase
        - buoyancy_force (optional)
        - buoyancy_center (optional)
        - drag_force (optional)
        - drag_torque_about_parent (optional)
        - liquid_state (optional)
        output_ports:
        - compensation_torque
    """

    optional_inputs = frozenset({"buoyancy_force", "buoyancy_center", "drag_force", "drag_torque_about_parent", "liquid_state"})

    def __init__(
        self, plant, model, config: ForceFieldCompensator, liquid_bodies: list[str] | None = None, skeleton: Skeleton | None = None
    ) -> None:
        super().__init__()
        sk = self.skeleton = skeleton or Skeleton(plant, model)
        self._cfg = config
        self._C = chain_matrices(sk, config.stance_chain, config.include_root)
        self._W = np.zeros((sk.n_bodies, 3))
        self._W[:, 2] = sk.masses * GRAVITY * config.gain
        # The liquid block lists its bodies in the character file's order (docs/LIQUID.md);
        # ``liquid_bodies`` maps its rows onto ours when given.
        names = liquid_bodies or sk.body_names
        self._rows = np.array([names.index(n) for n in sk.body_names], dtype=int)
        self._same_rows = len(names) == sk.n_bodies and bool(np.all(self._rows == np.arange(sk.n_bodies)))
        self._no_buoyancy = np.zeros((sk.n_bodies, 3))
        self._tau = np.empty((sk.n_joints, 3))
        # ``force_field_generalized_forces``'s fixed arrays: chain matrices of both stances, weights, buoyancy gain, tree, tau buffer.
        self._field = (self._C, self._W, config.buoyancy_gain, sk.tree, self._tau)
        nb = len(names)
        self._sl = SensorLayout(sk.n_bodies)
        self._sensors = self.DeclareVectorInputPort("sensors", self._sl.size)
        self._phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
        self._buoyancy = self.DeclareVectorInputPort("buoyancy_force", 3 * nb)
        self._center = self.DeclareVectorInputPort("buoyancy_center", 3 * nb)
        self._drag = self.DeclareVectorInputPort("drag_force", 3 * nb)
        self._drag_torque = self.DeclareVectorInputPort("drag_torque_about_parent", 3 * nb)
        self._liquid_state = self.DeclareVectorInputPort("liquid_state", 3)
        # Parent joint of each body (the one whose child it is); the root's drag torque is about its origin.
        self._parent_joint = np.full(sk.n_bodies, -1, dtype=int)
        self._parent_joint[sk.child] = np.arange(sk.n_joints)
        # Per stance: which bodies' drag is compensated.
        if config.drag_bodies == "all":
            self._drag_mask = np.ones((2, sk.n_bodies))
        else:
            self._drag_mask = np.array([sk.subtree[sk.j(h)] for h in ("r_hip", "l_hip")], float)
        # Per stance: joints between the support body and the pelvis (their chain rows hold -1s).
        self._stance_chain_joints = [np.flatnonzero((self._C[s] < 0).any(axis=1)) for s in range(2)]
        self.DeclareVectorOutputPort(
            "compensation_torque",
            sk.nv,
            self._calc,
            prerequisites_of_calc={
                self._sensors.ticket(),
                self._phase.ticket(),
                self._buoyancy.ticket(),
                self._center.ticket(),
                self._drag.ticket(),
                self._drag_torque.ticket(),
                self._liquid_state.ticket(),
            },
        )

    def joint_torques(
        self,
        R: np.ndarray,
        p: np.ndarray,
        stance: int,
        buoyancy: np.ndarray | None = None,
        center: np.ndarray | None = None,
        drag: np.ndarray | None = None,
        drag_torque: np.ndarray | None = None,
    ) -> np.ndarray:
        """World joint torques (n_joints, 3): body rotations R, COMs p, buoyancy forces and centres, drag
        forces and their torques about each body's parent joint (all (n_bodies, 3))."""
        sk = self.skeleton
        tau = np.empty((sk.n_joints, 3))
        has_buoyancy = buoyancy is not None and center is not None
        b = np.ascontiguousarray(buoyancy, dtype=float) if has_buoyancy else self._no_buoyancy
        c = np.ascontiguousarray(center, dtype=float) if has_buoyancy else self._no_buoyancy
        force_field_torques(R, p, self._C[stance], self._W, b, c, self._cfg.buoyancy_gain, has_buoyancy, sk.parent, sk.pos_in_parent, tau)
        if drag is not None and drag_torque is not None and self._cfg.drag_gain > 0:
            tau += self.drag_torques(R, p, stance, drag, drag_torque)
        return tau

    def drag_torques(self, R: np.ndarray, p: np.ndarray, stance: int, drag: np.ndarray, drag_torque: np.ndarray) -> np.ndarray:
        """The drag part of ``joint_torques``: ``drag_gain`` of the drag on the compensated bodies,
        carried along the chains, without the yaw part on the stance chain beyond ``drag_stance_yaw``."""
        sk, C = self.skeleton, self._C[stance]
        pj = sk.joint_positions_world(R, p)
        mask = self._drag_mask[stance][:, None]
        Fd = -self._cfg.drag_gain * drag * mask
        pJ = np.where((self._parent_joint >= 0)[:, None], pj[np.maximum(self._parent_joint, 0)], p)
        A_drag = C @ (cross(pJ, Fd) - self._cfg.drag_gain * drag_torque * mask)
        B_drag = C @ Fd
        tau_drag = A_drag - cross(pj, B_drag)
        tau_drag[self._stance_chain_joints[stance], 2] *= self._cfg.drag_stance_yaw
        return tau_drag

    def drag_share(self, liquid_state: np.ndarray | None) -> float:
        """Share of the measured drag that ``drag_gain`` applies to: 1 without a baseline, else the
        part beyond the baseline liquid's drag (0 without the liquid's state to compare with)."""
        if self._cfg.drag_gain <= 0:
            return 0.0
        baseline = self._cfg.drag_baseline
        if baseline <= 0:
            return 1.0
        if liquid_state is None:
            return 0.0
        product = float(liquid_state[1]) * float(liquid_state[2])
        return max(0.0, 1.0 - baseline / product) if product > 0 else 0.0

    def _calc(self, context: Context, output: BasicVector) -> None:
        sensors, n = self._sensors.Eval(context), self._sl.n
        R, p = sensors[: 9 * n].reshape(n, 3, 3), sensors[9 * n : 12 * n].reshape(n, 3)
        stance = round(float(self._phase.Eval(context)[0]))
        buoyancy = center = None
        if self.has_input(self._buoyancy, context) and self.has_input(self._center, context):
            buoyancy = self._buoyancy.Eval(context).reshape(-1, 3)
            center = self._center.Eval(context).reshape(-1, 3)
            if not self._same_rows:
                buoyancy, center = buoyancy[self._rows], center[self._rows]
        drag = drag_torque = None
        share = 0.0
        if self._cfg.drag_gain > 0:  # the liquid's state is read only when a baseline needs it
            needs_state = self._cfg.drag_baseline > 0 and self.has_input(self._liquid_state, context)
            share = self.drag_share(self._liquid_state.Eval(context) if needs_state else None)
        if share > 0 and self.has_input(self._drag, context) and self.has_input(self._drag_torque, context):
            drag = share * self._drag.Eval(context).reshape(-1, 3)[self._rows]
            drag_torque = share * self._drag_torque.Eval(context).reshape(-1, 3)[self._rows]
        sk = self.skeleton
        out = output.get_mutable_value()
        out.fill(0.0)
        if drag is None:
            has_buoyancy = buoyancy is not None
            b = buoyancy if has_buoyancy else self._no_buoyancy
            c = center if has_buoyancy else self._no_buoyancy
            force_field_generalized_forces(R, p, stance, b, c, has_buoyancy, self._field, out[6:])
        else:
            tau = self.joint_torques(R, p, stance, buoyancy, center, drag, drag_torque)
            torque_to_generalized_kernel(R, tau, sk.dof_body, sk.dof_axis, sk.dof_joint, out[6:])


@njit
def force_field_generalized_forces(
    R: np.ndarray, p: np.ndarray, stance: int, buoyancy: np.ndarray, center: np.ndarray, has_buoyancy: bool, field: tuple, out: np.ndarray
) -> None:
    """``force_field_torques`` of the ``stance`` into ``tau`` and their generalized forces into ``out`` (the
    joint DOFs): the compensation without drag. ``field`` = chain matrices of both stances (2, n_joints,
    n_bodies), W, buoyancy gain, ``Skeleton.tree``, tau."""
    C, W, buoyancy_gain, tree, tau = field
    parent, pos_in_parent, dof_body, dof_axis, dof_joint = tree
    force_field_torques(R, p, C[stance], W, buoyancy, center, buoyancy_gain, has_buoyancy, parent, pos_in_parent, tau)
    torque_to_generalized_kernel(R, tau, dof_body, dof_axis, dof_joint, out)


@njit
def force_field_torques(
    R: np.ndarray,
    p: np.ndarray,
    C: np.ndarray,
    W: np.ndarray,
    buoyancy: np.ndarray,
    center: np.ndarray,
    buoyancy_gain: float,
    has_buoyancy: bool,
    parent: np.ndarray,
    pos_in_parent: np.ndarray,
    tau: np.ndarray,
) -> None:
    """``tau`` (n_joints, 3) = sum_i C_ji [(p_i - p_j) x W_i + (b_i - p_j) x F_B,i], F_B = -gain x buoyancy (no drag)."""
    n_joints, n_bodies = C.shape
    pj = np.empty((n_joints, 3))
    joint_positions_kernel(R, p, parent, pos_in_parent, pj)
    moment = np.empty((n_bodies, 3))  # per body: p x W (+ b x F_B)
    force = np.empty((n_bodies, 3))  # per body: W (+ F_B)
    for i in range(n_bodies):
        x, f = p[i], W[i]
        moment[i, 0] = x[1] * f[2] - x[2] * f[1]
        moment[i, 1] = x[2] * f[0] - x[0] * f[2]
        moment[i, 2] = x[0] * f[1] - x[1] * f[0]
        force[i, 0], force[i, 1], force[i, 2] = f[0], f[1], f[2]
        if has_buoyancy:
            b = center[i]
            f0, f1, f2 = -buoyancy_gain * buoyancy[i, 0], -buoyancy_gain * buoyancy[i, 1], -buoyancy_gain * buoyancy[i, 2]
            moment[i, 0] += b[1] * f2 - b[2] * f1
            moment[i, 1] += b[2] * f0 - b[0] * f2
            moment[i, 2] += b[0] * f1 - b[1] * f0
            force[i, 0] += f0
            force[i, 1] += f1
            force[i, 2] += f2
    for j in range(n_joints):
        A0 = A1 = A2 = B0 = B1 = B2 = 0.0
        for i in range(n_bodies):
            c = C[j, i]
            if c != 0.0:
                A0 += c * moment[i, 0]
                A1 += c * moment[i, 1]
                A2 += c * moment[i, 2]
                B0 += c * force[i, 0]
                B1 += c * force[i, 1]
                B2 += c * force[i, 2]
        x = pj[j]
        tau[j, 0] = A0 - (x[1] * B2 - x[2] * B1)
        tau[j, 1] = A1 - (x[2] * B0 - x[0] * B2)
        tau[j, 2] = A2 - (x[0] * B1 - x[1] * B0)


def make_force_field_compensator(config: ForceFieldCompensator, ctx: BuildContext) -> ForceFieldCompensatorSystem:
    where = f"{ctx.source}: blocks.{ctx.slot}"
    if config.stance_chain not in STANCE_CHAINS:
        raise ConfigError(f"{where}.stance_chain: {config.stance_chain!r}; allowed: {', '.join(STANCE_CHAINS)}")
    if config.drag_bodies not in ("swing_leg", "all"):
        raise ConfigError(f"{where}.drag_bodies: {config.drag_bodies!r}; allowed: swing_leg, all")
    if not (0.0 <= config.gain <= 2.0 and 0.0 <= config.buoyancy_gain <= 2.0 and 0.0 <= config.drag_gain <= 2.0):
        raise ConfigError(
            f"{where}: gain {config.gain}, buoyancy_gain {config.buoyancy_gain}, drag_gain {config.drag_gain}; allowed: 0 to 2"
        )
    if not (math.isfinite(config.drag_stance_yaw) and 0.0 <= config.drag_stance_yaw <= 1.0):
        raise ConfigError(f"{where}.drag_stance_yaw: {config.drag_stance_yaw!r}; allowed: 0 to 1")
    if not (math.isfinite(config.drag_baseline) and 0.0 <= config.drag_baseline <= 1e5):
        raise ConfigError(f"{where}.drag_baseline: {config.drag_baseline!r}; allowed: 0 to 1e5 kg/m^3 (water: 1000)")
    return ForceFieldCompensatorSystem(ctx.plant, ctx.model, config, [b.name for b in ctx.model.spec.bodies], skeleton=ctx.skeleton)


REGISTRY.add(ForceFieldCompensator, make_force_field_compensator)
