"""Where the liquid is and what it is at a given time: the one rule shared by the forces and the visuals.

The surface height above the floor at world (x, y) and time t is

    h(x, t) = max(0, base(x) + H(t) - liquid.height)

where ``base`` is the piecewise-linear ``liquid.profile`` (constant ``liquid.height``
without a profile) and H(t) is the current height parameter: ``liquid.height``
changed by the ``schedule`` (or the ``liquid_parameters`` input when connected). So a
new height shifts a profile by the difference, and without a profile it is simply the
height. Density and viscosity are piecewise constant in time in the same way.
"""

import bisect
import math

import numpy as np

from hydrowalk.errors import ConfigError
from hydrowalk.liquid.medium import Liquid


def check_liquid(liquid: Liquid, where: str) -> None:
    """Raise ConfigError for a liquid no simulation can use (one line: where, key, allowed)."""

    def finite(key: str, value: float | None, low: float = 0.0) -> None:
        if value is None:
            return
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ConfigError(f"{where}: liquid.{key}: {value!r} is not a finite number")
        if value < low:
            raise ConfigError(f"{where}: liquid.{key}: {value} must be >= {low}")

    finite("height", liquid.height)
    finite("density", liquid.density)
    finite("viscosity", liquid.viscosity)
    if len(liquid.current) != 3:
        raise ConfigError(f"{where}: liquid.current: {liquid.current!r} must be three numbers [m/s]")
    for i, c in enumerate(liquid.current):
        finite(f"current[{i}]", c, -math.inf)
    last_x = -math.inf
    for i, knot in enumerate(liquid.profile):
        if len(knot) != 2:
            raise ConfigError(f"{where}: liquid.profile[{i}]: {knot!r} must be [x, height]")
        finite(f"profile[{i}].x", knot[0], -math.inf)
        finite(f"profile[{i}].height", knot[1])
        if knot[0] <= last_x:
            raise ConfigError(
                f"{where}: liquid.profile[{i}]: x = {knot[0]} must be greater than the previous knot's x = {last_x}"
            )
        last_x = knot[0]
    last_t = -math.inf
    for i, change in enumerate(liquid.schedule):
        finite(f"schedule[{i}].time", change.time, -math.inf)
        if change.time < last_t:
            raise ConfigError(
                f"{where}: liquid.schedule[{i}].time: {change.time} comes before the previous change at {last_t}; list changes in time order"
            )
        last_t = change.time
        finite(f"schedule[{i}].height", change.height)
        finite(f"schedule[{i}].density", change.density)
        finite(f"schedule[{i}].viscosity", change.viscosity)


class LiquidTimeline:
    """The liquid's (height parameter H, density, viscosity) over time and its surface in space."""

    def __init__(self, liquid: Liquid) -> None:
        self.liquid = liquid
        self.reference_height = float(liquid.height)
        if liquid.profile:
            self.profile = np.array(liquid.profile, dtype=float).reshape(-1, 2)
        else:
            self.profile = np.array([[0.0, liquid.height]], dtype=float)
        state = (float(liquid.height), float(liquid.density), float(liquid.viscosity))
        self.initial = state
        self.times: list[float] = []
        self.states: list[tuple[float, float, float]] = []
        for change in liquid.schedule:
            state = (
                state[0] if change.height is None else float(change.height),
                state[1] if change.density is None else float(change.density),
                state[2] if change.viscosity is None else float(change.viscosity),
            )
            self.times.append(float(change.time))
            self.states.append(state)

    @property
    def varies_in_time(self) -> bool:
        return bool(self.times)

    def state_at(self, time: float) -> tuple[float, float, float]:
        """(height parameter H [m], density [kg/m^3], viscosity factor [-]) in force at ``time``."""
        k = bisect.bisect_right(self.times, time)
        return self.initial if k == 0 else self.states[k - 1]

    def offset(self, height: float) -> float:
        """Shift added to the profile for height parameter ``height`` [m]."""
        return height - self.reference_height

    def surface(self, x: np.ndarray | float, height: float) -> np.ndarray:
        """Surface height above the floor at world x for height parameter ``height`` [m]."""
        base = np.interp(x, self.profile[:, 0], self.profile[:, 1])
        return np.maximum(0.0, base + self.offset(height))

    def max_surface(self, height: float) -> float:
        """Highest surface anywhere for height parameter ``height`` [m]."""
        return max(0.0, float(self.profile[:, 1].max()) + self.offset(height))

    def heights_ever(self) -> list[float]:
        """Every height parameter the schedule takes, initial one first."""
        return [self.initial[0]] + [s[0] for s in self.states]
