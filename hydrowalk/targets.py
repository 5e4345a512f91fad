"""``TargetSource``: the run's targets (sagittal speed, coronal speed, step width) over time."""

import dataclasses

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from hydrowalk.scenario import Scenario, Target


@dataclasses.dataclass
class ApproachedTarget(Target):
    """A run's targets behind the diagram's walk-in (``start.approach_speed``): until
    ``approach_time`` the speeds are (approach_speed, 0), then they move to the run's own targets
    at ``approach_rate``; the run's schedule is followed as given once the walk-in has caught up."""

    approach_speed: float = 0.6
    """Sagittal target of the walk-in [m/s]."""
    approach_time: float = 5.0
    """When the walk-in ends [s]."""
    approach_rate: float = 0.25
    """Rate of the move to the run's targets [m/s per s]."""


def commanded_target(scenario: Scenario) -> Target:
    """The targets a run commands: ``scenario.target`` behind the start's walk-in, if any. A walk-in
    at the run's own first speeds (coronal 0) changes nothing and is left out."""
    target, start = scenario.target, scenario.start
    if start.approach_speed is None or (start.approach_speed == target.sagittal_speed and target.coronal_speed == 0.0):
        return target
    fields = {f.name: getattr(target, f.name) for f in dataclasses.fields(Target)}
    return ApproachedTarget(**fields, approach_speed=start.approach_speed, approach_time=start.approach_time, approach_rate=start.approach_rate)


def target_at(target: Target, t: float) -> np.ndarray:
    """[sagittal speed, coronal speed, step width] in force at time t.

    With ``max_speed_rate`` > 0 the two speeds move from their value at each change towards the
    new one at that rate (the step width still jumps)."""
    value = np.array([target.sagittal_speed, target.coronal_speed, target.step_width])
    rate = float(target.max_speed_rate)
    t_last = None
    goal = value.copy()
    for change in target.schedule:
        if change.time > t:
            break
        if rate > 0 and t_last is not None:
            value[:2] = ramp_toward(value[:2], goal[:2], rate * (change.time - t_last))
        for i, key in enumerate(("sagittal_speed", "coronal_speed", "step_width")):
            v = getattr(change, key)
            if v is not None:
                goal[i] = v
        value[2] = goal[2]
        if rate <= 0:
            value[:2] = goal[:2]
        t_last = change.time
    if rate > 0 and t_last is not None:
        value[:2] = ramp_toward(value[:2], goal[:2], rate * (t - t_last))
    if isinstance(target, ApproachedTarget):
        walk_in = np.array([target.approach_speed, 0.0])
        value[:2] = ramp_toward(walk_in, value[:2], target.approach_rate * max(0.0, t - target.approach_time))
    return value


def ramp_toward(start: np.ndarray, goal: np.ndarray, reach: float) -> np.ndarray:
    """``start`` moved toward ``goal`` by at most ``reach`` per component."""
    return start + np.clip(goal - start, -reach, reach)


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
