"""Meshcat drawing of the liquid (translucent volume and surface) and of the pool.

The water follows the environment's depth profile and its height over time: a
``WaterVisual`` publishes periodically and, whenever the height parameter changes,
shows the water drawn for the new level (each level is drawn once, at
``water/level_<mm>``, and switched with the ``visible`` property). Visibility changes
are recorded with their simulated time, so Meshcat recordings (and ``StaticHtml``
exports) replay the rising and falling water. The pool floor and walls are drawn
once when ``pool.enabled``.

The builder calls ``add_water_visual(builder, meshcat, environment, liquid_system)``;
with a liquid system the drawing follows its ``liquid_state`` output (so a connected
``liquid_parameters`` input moves the drawn water too), without one it follows the
environment's schedule.
"""

import dataclasses

import numpy as np
from pydrake.geometry import Box as DrakeBox
from pydrake.geometry import Meshcat, Rgba
from pydrake.math import RigidTransform
from pydrake.systems.framework import BasicVector, Context, DiagramBuilder, LeafSystem

from hydrowalk.environment import Environment, floor_extent
from hydrowalk.liquid.surface import LiquidTimeline


@dataclasses.dataclass
class WaterStyle:
    """Colours and drawing options of the water and the pool."""

    volume_rgba: list[float] = dataclasses.field(default_factory=lambda: [0.15, 0.45, 0.85, 0.22])
    """RGBA of the liquid's body."""
    surface_rgba: list[float] = dataclasses.field(default_factory=lambda: [0.3, 0.6, 0.95, 0.45])
    """RGBA of the free surface."""
    pool_floor_rgba: list[float] = dataclasses.field(default_factory=lambda: [0.62, 0.8, 0.84, 1.0])
    """RGBA of the pool floor."""
    wall_rgba: list[float] = dataclasses.field(default_factory=lambda: [0.86, 0.86, 0.8, 1.0])
    """RGBA of the pool walls."""
    publish_period: float = 1.0 / 32.0
    """How often the drawing checks for a new height [s]. Default 1/32."""
    level_resolution: float = 0.001
    """Heights closer than this share one drawn level [m]. Default 0.001."""


def water_extent(environment: Environment) -> tuple[tuple[float, float], tuple[float, float]]:
    """(x range, y range) the water is drawn over: the pool's inside, else the floor's drawn extent."""
    pool = environment.pool
    if pool.enabled:
        return (float(pool.x_range[0]), float(pool.x_range[1])), (-0.5 * pool.width, 0.5 * pool.width)
    return floor_extent(environment.ground)


def surface_polyline(
    timeline: LiquidTimeline, height: float, x_range: tuple[float, float]
) -> tuple[np.ndarray, np.ndarray]:
    """Exact breakpoints (x, surface height) of the piecewise-linear, floor-clamped surface over x_range."""
    x0, x1 = x_range
    knots = timeline.profile[:, 0]
    xs = [x0, x1, *[x for x in knots if x0 < x < x1]]
    offset = timeline.offset(height)
    raw = timeline.profile[:, 1] + offset
    for k in range(len(knots) - 1):
        # Where the shifted profile crosses the floor, the clamp adds a corner.
        if (raw[k] < 0.0) != (raw[k + 1] < 0.0):
            x = knots[k] + (knots[k + 1] - knots[k]) * (-raw[k]) / (raw[k + 1] - raw[k])
            if x0 < x < x1:
                xs.append(float(x))
    xs = np.unique(np.asarray(xs, float))
    return xs, timeline.surface(xs, height)


def water_meshes(
    xs: np.ndarray, heights: np.ndarray, y_range: tuple[float, float]
) -> tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]:
    """Triangle meshes (vertices 3 x N, faces 3 x M) of the water's closed volume and of its surface."""
    y0, y1 = y_range
    n = len(xs)
    # Vertices per x: bottom-front, top-front, bottom-back, top-back.
    vertices = np.zeros((4 * n, 3))
    vertices[0::4] = np.column_stack([xs, np.full(n, y0), np.zeros(n)])
    vertices[1::4] = np.column_stack([xs, np.full(n, y0), heights])
    vertices[2::4] = np.column_stack([xs, np.full(n, y1), np.zeros(n)])
    vertices[3::4] = np.column_stack([xs, np.full(n, y1), heights])
    volume_faces, surface_faces = [], []
    for k in range(n - 1):
        if heights[k] <= 0.0 and heights[k + 1] <= 0.0:
            continue
        a, b = 4 * k, 4 * (k + 1)
        top = [(a + 1, b + 1, b + 3), (a + 1, b + 3, a + 3)]
        surface_faces += top
        volume_faces += top
        volume_faces += [(a, b + 2, b), (a, a + 2, b + 2)]  # bottom
        volume_faces += [(a, b, b + 1), (a, b + 1, a + 1)]  # front side (y0)
        volume_faces += [(a + 2, b + 3, b + 2), (a + 2, a + 3, b + 3)]  # back side (y1)
    for k, sign in ((0, -1), (n - 1, 1)):
        if heights[k] > 0.0:
            a = 4 * k
            volume_faces += (
                [(a, a + 1, a + 3), (a, a + 3, a + 2)] if sign < 0 else [(a, a + 3, a + 1), (a, a + 2, a + 3)]
            )
    if not volume_faces:
        return (np.zeros((3, 0)), np.zeros((3, 0), dtype=np.int32)), (
            np.zeros((3, 0)),
            np.zeros((3, 0), dtype=np.int32),
        )

    def pack(faces: list[tuple[int, int, int]], lift: float) -> tuple[np.ndarray, np.ndarray]:
        v = vertices.copy()
        v[:, 2] += lift * (v[:, 2] > 0)
        return np.asfortranarray(v.T), np.asfortranarray(np.array(faces, dtype=np.int32).T)

    return pack(volume_faces, 0.0), pack(surface_faces, 0.002)


class WaterVisual(LeafSystem):
    """Draws the liquid and the pool of an environment in Meshcat, following height changes.

    .. pydrake_system::

        name: WaterVisual
        input_ports:
        - liquid_state (optional)

    ``liquid_state`` = [height parameter (m), density, viscosity], as output by
    LiquidForcesSystem; without it the environment's schedule gives the height.
    """

    def __init__(
        self, meshcat: Meshcat, environment: Environment, style: WaterStyle | None = None, prefix: str = "water"
    ) -> None:
        LeafSystem.__init__(self)
        self._meshcat = meshcat
        self._environment = environment
        self._style = style or WaterStyle()
        self._prefix = prefix
        self._timeline = LiquidTimeline(environment.liquid)
        self._x_range, self._y_range = water_extent(environment)
        self._drawn_levels: set[int] = set()
        self._shown_level: int | None = None
        self._state_port = self.DeclareVectorInputPort("liquid_state", BasicVector(3))
        self.optional_inputs = frozenset({"liquid_state"})
        self.DeclareInitializationPublishEvent(self._publish)
        self.DeclarePeriodicPublishEvent(self._style.publish_period, 0.0, self._publish)
        self.DeclareForcedPublishEvent(self._publish)
        self._draw_pool()

    @property
    def shown_level_path(self) -> str | None:
        """Meshcat path of the water level on display (None before the first publish)."""
        return None if self._shown_level is None else self._level_path(self._shown_level)

    def _level_path(self, level: int) -> str:
        return f"{self._prefix}/level_{level}"

    def _height(self, context: Context) -> float:
        if self._state_port.HasValue(context):
            return float(self._state_port.Eval(context)[0])
        return self._timeline.state_at(context.get_time())[0]

    def _draw_level(self, level: int, height: float, time: float) -> None:
        path = self._level_path(level)
        xs, heights = surface_polyline(self._timeline, height, self._x_range)
        (volume_v, volume_f), (surface_v, surface_f) = water_meshes(xs, heights, self._y_range)
        if volume_f.shape[1]:
            self._meshcat.SetTriangleMesh(f"{path}/volume", volume_v, volume_f, Rgba(*self._style.volume_rgba))
            self._meshcat.SetTriangleMesh(f"{path}/surface", surface_v, surface_f, Rgba(*self._style.surface_rgba))
        else:
            self._meshcat.SetTransform(path, RigidTransform())  # an empty group: dry
        if time > 0.0:
            # Hidden in the recording until it appears.
            self._meshcat.SetProperty(path, "visible", False, time_in_recording=0.0)
        self._drawn_levels.add(level)

    def _publish(self, context: Context) -> None:
        height = self._height(context)
        if not np.isfinite(height):
            return
        level = round(height / self._style.level_resolution)
        if level == self._shown_level:
            return
        time = context.get_time()
        if level not in self._drawn_levels:
            self._draw_level(level, level * self._style.level_resolution, time)
        if self._shown_level is not None:
            self._meshcat.SetProperty(self._level_path(self._shown_level), "visible", False, time_in_recording=time)
        self._meshcat.SetProperty(self._level_path(level), "visible", True, time_in_recording=time)
        self._shown_level = level

    def _draw_pool(self) -> None:
        pool = self._environment.pool
        if not pool.enabled:
            return
        (x0, x1), (y0, y1) = water_extent(self._environment)
        t, h = pool.wall_thickness, pool.wall_height
        length, width = x1 - x0, y1 - y0
        floor = f"{self._prefix}/pool/floor"
        self._meshcat.SetObject(floor, DrakeBox(length, width, 0.02), Rgba(*self._style.pool_floor_rgba))
        self._meshcat.SetTransform(floor, RigidTransform([0.5 * (x0 + x1), 0.5 * (y0 + y1), -0.0095]))
        walls = {
            "wall_left": ((length + 2 * t, t, h), (0.5 * (x0 + x1), y1 + 0.5 * t, 0.5 * h)),
            "wall_right": ((length + 2 * t, t, h), (0.5 * (x0 + x1), y0 - 0.5 * t, 0.5 * h)),
            "wall_start": ((t, width, h), (x0 - 0.5 * t, 0.5 * (y0 + y1), 0.5 * h)),
            "wall_end": ((t, width, h), (x1 + 0.5 * t, 0.5 * (y0 + y1), 0.5 * h)),
        }
        for name, (size, centre) in walls.items():
            path = f"{self._prefix}/pool/{name}"
            self._meshcat.SetObject(path, DrakeBox(*size), Rgba(*self._style.wall_rgba))
            self._meshcat.SetTransform(path, RigidTransform(list(centre)))


def add_water_visual(
    builder: DiagramBuilder,
    meshcat: Meshcat,
    environment: Environment,
    liquid_system: LeafSystem | None = None,
    style: WaterStyle | None = None,
) -> WaterVisual:
    """Add a WaterVisual to ``builder``; wire it to ``liquid_system``'s ``liquid_state`` output if given."""
    visual = builder.AddSystem(WaterVisual(meshcat, environment, style))
    visual.set_name("water_visual")
    if liquid_system is not None and liquid_system.HasOutputPort("liquid_state"):
        builder.Connect(liquid_system.GetOutputPort("liquid_state"), visual.GetInputPort("liquid_state"))
    return visual
