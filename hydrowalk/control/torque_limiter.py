"""``!TorqueLimiter``: sum the torque contributions, clamp to the effort limits, hold at 1 kHz.

Inputs ``pd_torque``, ``compensation_torque`` and ``velocity_torque`` (generalized
forces, size nv; the last two optional) are summed (and, with a gait-initiation block,
blended with its ``start_torque`` by its ``start_weight`` w: (1 - w) sum + w start)
and clamped per joint DOF to the
character's effort limits (hips and knees 200 N m, others 100 N m: bip.yaml). The
result is latched every ``period`` seconds (a zero-order hold in discrete state), so
the controller blocks upstream are evaluated once per period, not once per plant
step. The floating base always gets zero.

Also outputs ``saturation``: per joint DOF, 1 where the last latched sum hit its limit.
"""

import dataclasses

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from hydrowalk._jit import njit
from hydrowalk.build_context import BuildContext
from hydrowalk.registry import REGISTRY


@dataclasses.dataclass
class TorqueLimiter:
    """Sum of torque contributions, clamped to the effort limits, latched every period."""

    period: float = 1e-3
    """Controller period: the torque is held between updates [s] (0 = no latch, every plant step)."""
    limit_scale: float = 1.0
    """Multiplies the character's effort limits [-]."""


class TorqueLimiterSystem(LeafSystem):
    """Torque sum + limits + zero-order hold.

    .. pydrake_system::

        name: TorqueLimiter
        input_ports:
        - pd_torque
        - compensation_torque (optional)
        - velocity_torque (optional)
        - start_torque (optional)
        - start_weight (optional)
        output_ports:
        - applied_generalized_force
        - saturation
    """

    optional_inputs = frozenset({"compensation_torque", "velocity_torque", "start_torque", "start_weight"})

    def __init__(self, nv: int, limits: np.ndarray, config: TorqueLimiter) -> None:
        super().__init__()
        self._nv = nv
        self._limits = np.asarray(limits, float) * config.limit_scale
        self._inputs = [self.DeclareVectorInputPort(n, nv) for n in ("pd_torque", "compensation_torque", "velocity_torque")]
        # From a gait-initiation block: total = (1 - w) (walking torques) + w start_torque.
        self._start_torque = self.DeclareVectorInputPort("start_torque", nv)
        self._start_weight = self.DeclareVectorInputPort("start_weight", 1)
        tickets = {p.ticket() for p in (*self._inputs, self._start_torque, self._start_weight)}
        self._period = config.period
        if config.period > 0:
            self._xd = self.DeclareDiscreteState(2 * nv)
            self.DeclarePeriodicDiscreteUpdateEvent(config.period, 0.0, self._update)
            self.DeclareVectorOutputPort("applied_generalized_force", nv, self._out_latched, prerequisites_of_calc={self.xd_ticket()})
            self.DeclareVectorOutputPort("saturation", nv, self._sat_latched, prerequisites_of_calc={self.xd_ticket()})
        else:
            self.DeclareVectorOutputPort("applied_generalized_force", nv, self._out_direct, prerequisites_of_calc=tickets)
            self.DeclareVectorOutputPort("saturation", nv, self._sat_direct, prerequisites_of_calc=tickets)

    def limited(self, context: Context) -> tuple[np.ndarray, np.ndarray]:
        """(clamped torque sum, 1 where the sum hit its limit) of the current inputs."""
        both = self._limited_both(context)
        return both[: self._nv], both[self._nv :]

    def _limited_both(self, context: Context) -> np.ndarray:
        total = np.zeros(self._nv)
        for port in self._inputs:
            if port.HasValue(context):
                total += port.Eval(context)
        if self._start_weight.HasValue(context):
            w = float(self._start_weight.Eval(context)[0])
            if w > 0.0:
                total *= 1.0 - w
                total += w * self._start_torque.Eval(context)
        out = np.empty(2 * self._nv)
        limit_torques(total, self._limits, out)
        return out

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        discrete_state.set_value(0, self._limited_both(context))

    def _out_latched(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state(0).get_value()[: self._nv])

    def _sat_latched(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state(0).get_value()[self._nv :])

    def _out_direct(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(self.limited(context)[0])

    def _sat_direct(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(self.limited(context)[1])


@njit
def limit_torques(total: np.ndarray, limits: np.ndarray, out: np.ndarray) -> None:
    """``out`` = [total clamped to +-limits (floating base 0), 1 where |total| >= limit > 0]."""
    nv = total.shape[0]
    for k in range(nv):
        out[k] = 0.0 if k < 6 else min(max(total[k], -limits[k]), limits[k])
        out[nv + k] = 1.0 if abs(total[k]) >= limits[k] and limits[k] > 0 else 0.0


def make_torque_limiter(config: TorqueLimiter, ctx: BuildContext) -> TorqueLimiterSystem:
    nv = ctx.plant.num_velocities()
    return TorqueLimiterSystem(nv, ctx.model.effort_limits(nv), config)


REGISTRY.add(TorqueLimiter, make_torque_limiter)
