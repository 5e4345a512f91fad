"""``TargetSource``: the run's targets (sagittal speed, coronal speed, step width) over time."""

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk.scenario import Target


def target_at(target: Target, t: float) -> np.ndarray:
    """[sagittal speed, coronal speed, step width] in force at time t."""
    value = np.array([target.sagittal_speed, target.coronal_speed, target.step_width])
    for change in target.schedule:
        if change.time > t:
            break
        for i, key in enumerate(("sagittal_speed", "coronal_speed", "step_width")):
            v = getattr(change, key)
            if v is not None:
                value[i] = v
    return value


class TargetSource(LeafSystem):
    """Outputs the scenario's targets, following its schedule.

    .. pydrake_system::

        name: TargetSource
        output_ports:
        - target
    """

    def __init__(self, target: Target) -> None:
        super().__init__()
        self.set_name("targets")
        self._target = target
        self.DeclareVectorOutputPort("target", 3, self._calc, prerequisites_of_calc={self.time_ticket()})

    def _calc(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(target_at(self._target, context.get_time()))
