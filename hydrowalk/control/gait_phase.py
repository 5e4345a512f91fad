"""``!GaitPhase``: stance side, phase phi = t / T since the last foot strike, step events.

Output ``gait_phase`` = [stance (0 left, 1 right), phi, step index, step event]:
the layout hydrowalk.telemetry logs and hydrowalk.metrics counts strikes from.
``step event`` is 1 during the first controller tick after a stance swap and 0
otherwise: blocks with once-per-step state update it on that tick.

The stance swaps when the swing foot (foot + toes) carries more than
``strike_force`` of vertical ground force after ``min_phase``, or at ``timeout_phase``
whatever the contact. It updates every ``period`` seconds (discrete state).
"""

import dataclasses

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from hydrowalk.build_context import BuildContext
from hydrowalk.control.reference import scenario_reference
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.errors import ConfigError
from hydrowalk.ports import ConnectedInputs
from hydrowalk.registry import REGISTRY

GAIT_PHASE_SIZE = 4


@dataclasses.dataclass
class GaitPhase:
    """Stance side and phase from foot strikes."""

    step_time: float = 0.0
    """Step time T [s]; 0 = the reference controller's. Default 0."""
    min_phase: float = 0.5
    """No stance swap before this phase [-]. Default 0.5."""
    timeout_phase: float = 1.5
    """Swap at this phase even without a strike [-]. Default 1.5."""
    strike_force: float = 20.0
    """Vertical force on the swing foot + toes that counts as a strike [N]. Default 20."""
    start_stance: int = 0
    """Stance at t = 0: 0 left, 1 right [-]. Default 0."""
    start_phase: float = 0.0
    """Phase at t = 0 (a mid-stride start begins at, e.g., 0.2) [-]. Default 0."""
    period: float = 1e-3
    """Update period [s]. Default 0.001."""


class GaitPhaseSystem(ConnectedInputs, LeafSystem):
    """Finite-state stance/phase tracker.

    .. pydrake_system::

        name: GaitPhase
        input_ports:
        - sensors
        - start_weight (optional)
        output_ports:
        - gait_phase
    """

    optional_inputs = frozenset({"start_weight"})

    def __init__(self, n_bodies: int, config: GaitPhase, step_time: float) -> None:
        super().__init__()
        self._T = float(step_time)
        self._cfg = config
        self._layout = SensorLayout(n_bodies)
        self._sensors = self.DeclareVectorInputPort("sensors", self._layout.size)
        # From a gait-initiation block: the step clock is held while it is in full control.
        self._start_weight = self.DeclareVectorInputPort("start_weight", 1)
        # State: stance, time of the last strike, step index, event flag.
        t0 = -config.start_phase * self._T
        self._xd = self.DeclareDiscreteState(np.array([float(config.start_stance), t0, 0.0, 0.0]))
        self.DeclarePeriodicDiscreteUpdateEvent(config.period, 0.0, self._update)
        self.DeclareVectorOutputPort(
            "gait_phase", GAIT_PHASE_SIZE, self._calc, prerequisites_of_calc={self.time_ticket(), self.xd_ticket()}
        )

    @property
    def step_time(self) -> float:
        return self._T

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        stance, t_start, step, event = context.get_discrete_state(0).get_value().tolist()
        t = context.get_time()
        if self.has_input(self._start_weight, context) and self._start_weight.Eval(context)[0] >= 1.0:
            discrete_state.set_value(0, np.array([stance, t - self._cfg.start_phase * self._T, step, 0.0]))
            return
        phi = (t - t_start) / self._T
        swing_force = self._sensors.Eval(context)[self._layout.foot_force.start + 1 - int(stance)]
        cfg = self._cfg
        if (phi >= cfg.min_phase and swing_force > cfg.strike_force) or phi >= cfg.timeout_phase:
            discrete_state.set_value(0, np.array([1.0 - stance, t, step + 1.0, 1.0]))
        elif event != 0.0:  # else the state stays as it is: Drake hands the update the current values
            discrete_state.set_value(0, np.array([stance, t_start, step, 0.0]))

    def _calc(self, context: Context, output: BasicVector) -> None:
        stance, t_start, step, event = context.get_discrete_state(0).get_value()
        output.SetFromVector([stance, (context.get_time() - t_start) / self._T, step, event])


def make_gait_phase(config: GaitPhase, ctx: BuildContext) -> GaitPhaseSystem:
    where = f"{ctx.source}: blocks.{ctx.slot}"
    if config.start_stance not in (0, 1):
        raise ConfigError(f"{where}.start_stance: {config.start_stance}; allowed: 0 (left), 1 (right)")
    if not 0.0 <= config.min_phase < config.timeout_phase:
        raise ConfigError(f"{where}: need 0 <= min_phase ({config.min_phase}) < timeout_phase ({config.timeout_phase})")
    T = config.step_time if config.step_time > 0 else scenario_reference(ctx).step_time
    return GaitPhaseSystem(len(ctx.model.spec.bodies), config, T)


REGISTRY.add(GaitPhase, make_gait_phase)
