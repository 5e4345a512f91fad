"""Environment files (``environments/*.yaml``): the ground, the pool, the liquid."""

import dataclasses
import math
from pathlib import Path

from hydrowalk.errors import ConfigError
from hydrowalk.liquid.medium import Liquid
from hydrowalk.liquid.surface import check_liquid
from hydrowalk.pushes import DIRECTIONS, Push
from hydrowalk.yaml_io import load_typed_file


@dataclasses.dataclass
class Ground:
    """The flat floor at z = 0."""

    friction: float = 0.8
    """Coulomb friction coefficient (static = dynamic) [-]. Default 0.8."""
    size: list[float] = dataclasses.field(default_factory=lambda: [60.0, 20.0])
    """Drawn extent of the floor along x and y [m] (the contact half-space is infinite). Default [60, 20]."""
    x_start: float = -5.0
    """Where the drawn floor (and open water) begins along x; it extends size[0] forward [m]. Default -5."""
    color: list[float] = dataclasses.field(default_factory=lambda: [0.55, 0.55, 0.5, 1.0])
    """RGBA of the floor, each 0 to 1 [-]. Default [0.55, 0.55, 0.5, 1]."""


def floor_extent(ground: Ground) -> tuple[tuple[float, float], tuple[float, float]]:
    """(x range, y range) of the drawn floor, centred on y = 0 [m]."""
    sx, sy = ground.size
    return (ground.x_start, ground.x_start + sx), (-0.5 * sy, 0.5 * sy)


@dataclasses.dataclass
class Pool:
    """Visible pool walls around the liquid (they collide with the character and balls)."""

    enabled: bool = False
    """Draw and collide the pool walls. Default false."""
    x_range: list[float] = dataclasses.field(default_factory=lambda: [-2.0, 40.0])
    """Extent of the pool along world x [m]. Default [-2, 40]."""
    width: float = 4.0
    """Inner width of the pool along world y, centred on y = 0 [m]. Default 4."""
    wall_height: float = 1.4
    """Height of the walls above the floor [m]. Default 1.4."""
    wall_thickness: float = 0.1
    """Wall thickness [m]. Default 0.1."""


@dataclasses.dataclass
class Environment:
    """Everything around the character."""

    name: str = ""
    """Short name, shown in metrics. Default empty."""
    description: str = ""
    """One line for people. Default empty."""
    ground: Ground = dataclasses.field(default_factory=Ground)
    """The floor."""
    pool: Pool = dataclasses.field(default_factory=Pool)
    """Pool walls."""
    liquid: Liquid = dataclasses.field(default_factory=Liquid)
    """The liquid (height 0 = dry ground)."""
    pushes: list[Push] = dataclasses.field(default_factory=list)
    """Balls thrown at the character, in time order. Default none."""


def validate_environment(env: Environment, where: str) -> None:
    """Raise ConfigError (one line: file, key, allowed values) for impossible values."""
    liq = env.liquid

    def check(key: str, value: float | None, low: float = 0.0) -> None:
        if value is None:
            return
        if not isinstance(value, (int, float)) or math.isnan(value) or math.isinf(value):
            raise ConfigError(f"{where}: {key}: {value!r} is not a finite number")
        if value < low:
            raise ConfigError(f"{where}: {key}: {value} must be >= {low}")

    check("ground.friction", env.ground.friction)
    check("ground.x_start", env.ground.x_start, -math.inf)
    numbers(where, "ground.size", env.ground.size, 2, "[length along x, width along y] in m, both > 0", low=1e-3)
    numbers(where, "ground.color", env.ground.color, 4, "[red, green, blue, alpha], each in [0, 1]", low=0.0, high=1.0)
    numbers(where, "pool.x_range", env.pool.x_range, 2, "[start, end] along x in m, start < end")
    if env.pool.x_range[0] >= env.pool.x_range[1]:
        raise ConfigError(f"{where}: pool.x_range: {env.pool.x_range!r} must be [start, end] with start < end [m]")
    for key in ("width", "wall_height", "wall_thickness"):
        value = getattr(env.pool, key)
        check(f"pool.{key}", value)
        if value <= 0:
            raise ConfigError(f"{where}: pool.{key}: {value} must be > 0 [m]")
    for i, change in enumerate(liq.schedule):
        if math.isfinite(change.time) and change.time < 0:
            raise ConfigError(f"{where}: liquid.schedule[{i}].time: {change.time} must be >= 0 s (the run starts at 0; put values in force from the start in liquid.height/density/viscosity)")
    check_liquid(liq, where)
    last_t = -math.inf
    for i, push in enumerate(env.pushes):
        check(f"pushes[{i}].time", push.time)
        if push.time < last_t:
            raise ConfigError(f"{where}: pushes[{i}].time: {push.time} comes before the previous push at {last_t}; list pushes in time order")
        last_t = push.time
        for key in ("mass", "radius", "speed", "launch_distance"):
            check(f"pushes[{i}].{key}", getattr(push, key))
            if getattr(push, key) <= 0:
                raise ConfigError(f"{where}: pushes[{i}].{key}: must be > 0")
        if push.direction not in DIRECTIONS:
            raise ConfigError(f"{where}: pushes[{i}].direction: {push.direction!r}; allowed: {', '.join(DIRECTIONS)}")


def numbers(where: str, key: str, values: list[float], count: int, meaning: str, low: float = -math.inf, high: float = math.inf) -> None:
    """Raise ConfigError unless ``values`` is ``count`` finite numbers in [low, high]."""
    if len(values) != count or not all(math.isfinite(v) and low <= v <= high for v in values):
        raise ConfigError(f"{where}: {key}: {values!r} must be {count} numbers: {meaning}")


def load_environment(path: Path | str, overlay: str | None = None) -> Environment:
    env = load_typed_file(Environment, Path(path), overlay)
    validate_environment(env, str(path))
    return env
