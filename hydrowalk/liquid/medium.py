"""The liquid an environment holds: surface height (constant, profiled along x, or
scheduled in time), density, viscosity factor and current."""

import dataclasses


@dataclasses.dataclass
class LiquidChange:
    """A step change of the liquid at a given simulated time."""

    time: float = 0.0
    """When the change takes effect [s]. Default 0."""
    height: float | None = None
    """New surface height above the floor [m]; unchanged when null. Shifts a depth profile by the difference. Default none."""
    density: float | None = None
    """New density [kg/m^3]; unchanged when null. Default none."""
    viscosity: float | None = None
    """New viscosity factor mu (1 = water, as in the paper) [-]; unchanged when null. Default none."""


@dataclasses.dataclass
class Liquid:
    """A body of liquid over a flat floor at z = 0.

    Water height means the depth of liquid above the floor (the paper's "liquid
    height"). With ``profile`` the surface height varies piecewise-linearly along
    world x (a pool with ramps); beyond its first and last knots it stays constant.
    """

    height: float = 0.0
    """Surface height above the floor [m]; 0 means dry. Ignored where ``profile`` is set. Default 0."""
    profile: list[list[float]] = dataclasses.field(default_factory=list)
    """Piecewise-linear surface height along x: [[x, height], ...] with x increasing [m, m]. Default none."""
    density: float = 1000.0
    """Liquid density rho [kg/m^3] (water: 1000). Default 1000."""
    viscosity: float = 1.0
    """Viscosity factor mu of the drag law F = 1/2 rho v^2 A Cd mu [-] (water: 1). Default 1."""
    current: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    """Uniform velocity of the liquid in the world frame [m/s]. Default [0, 0, 0]."""
    schedule: list[LiquidChange] = dataclasses.field(default_factory=list)
    """Step changes over time, applied in time order. Default none."""
