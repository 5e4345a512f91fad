"""``!LiveControls``: Meshcat sliders and buttons that drive a running diagram.

The block puts these controls on the Meshcat page (labels exact, keys in brackets)::

    Sagittal speed [m/s]   0 to 1.2       (ArrowDown / ArrowUp)
    Coronal speed [m/s]    -0.3 to 0.3    (ArrowRight / ArrowLeft: +y is the character's left)
    Water height [m]       0 to 1.2       (KeyS / KeyW)
    Density [kg/m^3]       500 to 2000    (KeyD / KeyE)
    Viscosity [-]          0.5 to 6       (KeyG / KeyT)
    Ball speed [m/s]       2 to 8         (KeyH / KeyY)
    Throw ball front / back / left / right  (KeyI / KeyK / KeyJ / KeyL)

and reads them every ``poll_period`` in a discrete update, so a change takes effect at the
next tick of this block. Its outputs are ordinary signals: ``target`` replaces the diagram's
scheduled targets and ``liquid_parameters`` feeds LiquidForces' optional input of that name,
so live control is a wiring choice. Without a Meshcat (a headless build) the block holds its
start values.
"""

import dataclasses

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, EventStatus, LeafSystem

from hydrowalk.build_context import BuildContext
from hydrowalk.errors import ConfigError
from hydrowalk.liquid.surface import LiquidTimeline
from hydrowalk.pushes import DIRECTIONS
from hydrowalk.registry import REGISTRY
from hydrowalk.targets import ramp_toward

SAGITTAL = "Sagittal speed [m/s]"
CORONAL = "Coronal speed [m/s]"
WATER_HEIGHT = "Water height [m]"
DENSITY = "Density [kg/m^3]"
VISCOSITY = "Viscosity [-]"
BALL_SPEED = "Ball speed [m/s]"
THROW = {direction: f"Throw ball {direction}" for direction in DIRECTIONS}
"""Button label of each throw direction (the side the ball comes from)."""
THROW_KEYS = {"front": "KeyI", "back": "KeyK", "left": "KeyJ", "right": "KeyL"}

SLIDERS: dict[str, tuple[float, float, float, str, str]] = {
    # label: (min, max, step, decrement key, increment key)
    SAGITTAL: (0.0, 1.2, 0.05, "ArrowDown", "ArrowUp"),
    CORONAL: (-0.3, 0.3, 0.05, "ArrowRight", "ArrowLeft"),
    WATER_HEIGHT: (0.0, 1.2, 0.05, "KeyS", "KeyW"),
    DENSITY: (500.0, 2000.0, 50.0, "KeyD", "KeyE"),
    VISCOSITY: (0.5, 6.0, 0.25, "KeyG", "KeyT"),
    BALL_SPEED: (2.0, 8.0, 0.2, "KeyH", "KeyY"),
}

# Discrete state layout.
GOAL, FROM, CHANGED, LIQUID, THROWS, SPEED, BASE = slice(0, 2), slice(2, 4), 4, slice(5, 8), slice(8, 12), 12, slice(13, 17)
WALKED_IN = 17  # 1 once the walk-in has caught up with the sliders
STATE_SIZE = 18


@dataclasses.dataclass
class LiveControls:
    """Meshcat sliders and buttons that set the targets, the liquid and ball throws while the diagram runs."""

    poll_period: float = 0.01
    """How often the block reads the sliders and buttons [s]. Default 0.01; allowed 1e-4 to 1."""
    max_speed_rate: float | None = None
    """The target speeds follow a slider at most this fast [m/s per s]; null = the diagram's
    ``target.max_speed_rate`` (0 = jumps). Default null."""
    ball_speed: float = 4.0
    """Start value of the ``Ball speed [m/s]`` slider [m/s]. Default 4.0: the paper throws at 5.4 to 6,
    which the paper diagram survives at some phases of its gait only (docs/LIVE.md)."""


@dataclasses.dataclass
class ControlValues:
    """Start values of the sliders."""

    sagittal_speed: float = 0.6
    """[m/s]"""
    coronal_speed: float = 0.0
    """[m/s]"""
    water_height: float = 0.5
    """Height parameter of the liquid [m] (LiquidForces' ``liquid_parameters[0]``)."""
    density: float = 1000.0
    """[kg/m^3]"""
    viscosity: float = 1.0
    """[-]"""
    ball_speed: float = 4.0
    """[m/s]"""

    def clamped(self) -> "ControlValues":
        """The values inside the sliders' ranges."""
        keys = (SAGITTAL, CORONAL, WATER_HEIGHT, DENSITY, VISCOSITY, BALL_SPEED)
        values = [min(max(v, SLIDERS[k][0]), SLIDERS[k][1]) for k, v in zip(keys, dataclasses.astuple(self), strict=True)]
        return ControlValues(*values)


class LiveControlsSystem(LeafSystem):
    """Reads Meshcat's sliders and buttons and outputs the targets, the liquid and the throws.

    .. pydrake_system::

        name: LiveControlsSystem
        output_ports:
        - target
        - liquid_parameters
        - ball_throws

    ``target`` (3) = [sagittal speed (m/s), coronal speed (m/s), step width (m)]: the speeds move
    from their value when a slider changed towards the slider's value at ``max_speed_rate``
    (jump when 0), as a scheduled target does; the step width is constant. With a ``walk_in``
    (the diagram's ``start.approach_speed``, ``approach_time``, ``approach_rate``) the speeds are
    held at (approach speed, 0) until the approach time after each start, then move to the
    sliders' at the approach rate, as ``hydrowalk run`` commands them; once they have caught up,
    the walk-in is over and the sliders are followed at ``max_speed_rate``. ``liquid_parameters``
    (3) = [water height (m), density (kg/m^3), viscosity (-)]. ``ball_throws`` (5) = clicks of
    ``Throw ball front``, ``back``, ``left``, ``right`` since the context was initialized, then
    the ``Ball speed [m/s]`` value.
    """

    def __init__(
        self,
        meshcat: Meshcat | None,
        start: ControlValues,
        step_width: float = 0.1,
        max_speed_rate: float = 0.0,
        poll_period: float = 0.01,
        walk_in: tuple[float, float, float] | None = None,
    ) -> None:
        LeafSystem.__init__(self)
        if not (isinstance(poll_period, (int, float)) and 1e-4 <= poll_period <= 1.0):
            raise ConfigError(f"LiveControls: poll_period: {poll_period!r} must be a number in [0.0001, 1]")
        if not (isinstance(max_speed_rate, (int, float)) and 0.0 <= max_speed_rate <= 100.0):
            raise ConfigError(f"LiveControls: max_speed_rate: {max_speed_rate!r} must be a number in [0, 100]")
        self._meshcat = meshcat
        self._start = start.clamped()
        self._step_width = float(step_width)
        self._rate = float(max_speed_rate)
        self._walk_in = walk_in
        if meshcat is not None:
            self._add_controls(meshcat, self._start)
        default = np.zeros(STATE_SIZE)
        self._set_values(default, self._values_now(), 0.0)
        state = self.DeclareDiscreteState(default)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        self.DeclarePeriodicDiscreteUpdateEvent(poll_period, 0.0, self._poll)
        xd = {self.discrete_state_ticket(state)}
        self.DeclareVectorOutputPort("target", 3, self._calc_target, prerequisites_of_calc={*xd, self.time_ticket()})
        self.DeclareVectorOutputPort("liquid_parameters", 3, self._calc_liquid, prerequisites_of_calc=xd)
        self.DeclareVectorOutputPort("ball_throws", 5, self._calc_throws, prerequisites_of_calc=xd)

    @staticmethod
    def _add_controls(meshcat: Meshcat, start: ControlValues) -> None:
        values = dict(zip((SAGITTAL, CORONAL, WATER_HEIGHT, DENSITY, VISCOSITY), dataclasses.astuple(start), strict=False))
        values[BALL_SPEED] = start.ball_speed
        existing_sliders, existing_buttons = set(meshcat.GetSliderNames()), set(meshcat.GetButtonNames())
        for label, (low, high, step, down, up) in SLIDERS.items():
            if label in existing_sliders:
                meshcat.DeleteSlider(label)
            meshcat.AddSlider(label, low, high, step, values[label], decrement_keycode=down, increment_keycode=up)
        for direction, label in THROW.items():
            if label in existing_buttons:
                meshcat.DeleteButton(label)
            meshcat.AddButton(label, THROW_KEYS[direction])

    def slider_values(self) -> np.ndarray:
        """The sliders now: [sagittal, coronal, water height, density, viscosity, ball speed]."""
        return self._values_now()[0]

    def _values_now(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(sliders [sag, cor, H, rho, mu, ball speed], cumulative clicks per direction) now."""
        if self._meshcat is None:
            s = self._start
            return np.array(dataclasses.astuple(s), float), np.zeros(4)
        m = self._meshcat
        sliders = np.array([m.GetSliderValue(label) for label in (SAGITTAL, CORONAL, WATER_HEIGHT, DENSITY, VISCOSITY, BALL_SPEED)])
        clicks = np.array([m.GetButtonClicks(THROW[d]) for d in DIRECTIONS], float)
        return sliders, clicks

    def _set_values(self, x: np.ndarray, now: tuple[np.ndarray, np.ndarray], time: float) -> None:
        sliders, clicks = now
        x[GOAL] = x[FROM] = sliders[0:2]
        x[CHANGED] = time
        x[LIQUID] = sliders[2:5]
        x[SPEED] = sliders[5]
        x[BASE] = clicks
        x[THROWS] = 0.0
        x[WALKED_IN] = float(self._walk_in is None)

    def _initialize(self, context: Context, discrete_state: DiscreteValues) -> EventStatus:
        x = discrete_state.get_mutable_vector().get_mutable_value()
        self._set_values(x, self._values_now(), context.get_time())
        return EventStatus.Succeeded()

    def _slider_speeds(self, x: np.ndarray, time: float) -> np.ndarray:
        """The speeds the sliders command at ``time``, without the walk-in."""
        if self._rate <= 0.0:
            return x[GOAL].copy()
        return ramp_toward(x[FROM], x[GOAL], self._rate * max(0.0, time - x[CHANGED]))

    def _walk_in_reach(self, time: float) -> float:
        """How far from (approach speed, 0) the walk-in lets the speeds be at ``time`` [m/s]."""
        _, until, rate = self._walk_in
        return rate * max(0.0, time - until)

    def _speeds(self, x: np.ndarray, time: float) -> np.ndarray:
        speeds = self._slider_speeds(x, time)
        if x[WALKED_IN] == 0.0:
            speeds = ramp_toward(np.array([self._walk_in[0], 0.0]), speeds, self._walk_in_reach(time))
        return speeds

    def _poll(self, context: Context, discrete_state: DiscreteValues) -> EventStatus:
        old = context.get_discrete_state_vector().value()
        x = discrete_state.get_mutable_vector().get_mutable_value()
        sliders, clicks = self._values_now()
        t = context.get_time()
        goal = sliders[0:2]
        if not np.array_equal(goal, old[GOAL]):
            x[FROM] = self._slider_speeds(old, t)
            x[GOAL] = goal
            x[CHANGED] = t
        if old[WALKED_IN] == 0.0:
            gap = np.abs(self._slider_speeds(x, t) - [self._walk_in[0], 0.0])
            x[WALKED_IN] = float(t >= self._walk_in[1] and bool(np.all(gap <= self._walk_in_reach(t))))
        x[LIQUID] = sliders[2:5]
        x[SPEED] = sliders[5]
        x[THROWS] = clicks - old[BASE]
        return EventStatus.Succeeded()

    def _calc_target(self, context: Context, output: BasicVector) -> None:
        x = context.get_discrete_state_vector().value()
        speeds = self._speeds(x, context.get_time())
        output.SetFromVector([speeds[0], speeds[1], self._step_width])

    def _calc_liquid(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state_vector().value()[LIQUID])

    def _calc_throws(self, context: Context, output: BasicVector) -> None:
        x = context.get_discrete_state_vector().value()
        output.SetFromVector([*x[THROWS], x[SPEED]])


def start_values(ctx: BuildContext, ball_speed: float = 4.0) -> ControlValues:
    """The sliders' start values for a diagram: its first target and its environment's liquid at time 0."""
    height, density, viscosity = LiquidTimeline(ctx.environment.liquid).state_at(0.0)
    target = ctx.scenario.target
    return ControlValues(target.sagittal_speed, target.coronal_speed, height, density, viscosity, ball_speed)


def make_live_controls(config: LiveControls, ctx: BuildContext) -> LiveControlsSystem:
    where = f"{ctx.source}: blocks.{ctx.slot}"
    if isinstance(config.ball_speed, bool) or not (isinstance(config.ball_speed, (int, float)) and 2.0 <= config.ball_speed <= 8.0):
        raise ConfigError(f"{where}: ball_speed: {config.ball_speed!r} must be a number in [2, 8]")
    rate = ctx.scenario.target.max_speed_rate if config.max_speed_rate is None else config.max_speed_rate
    start = ctx.scenario.start
    walk_in = None if start.approach_speed is None else (start.approach_speed, start.approach_time, start.approach_rate)
    try:
        return LiveControlsSystem(
            ctx.meshcat, start_values(ctx, config.ball_speed), ctx.scenario.target.step_width, rate, config.poll_period, walk_in
        )
    except ConfigError as e:
        raise ConfigError(f"{where}: {str(e).removeprefix('LiveControls: ')}") from None


REGISTRY.add(LiveControls, make_live_controls)
