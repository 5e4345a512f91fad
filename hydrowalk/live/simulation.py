"""The live run behind ``hydrowalk live``: a diagram with a ``!LiveControls`` block, simulated
frame by frame at a chosen multiple of real time, driven from the Meshcat page.

What is a Drake signal and what is not: the targets, the liquid and the throw requests are
outputs of the controls block, wired into the diagram like any other block. What the simulation
itself does between frames is what no system may do to another: placing a ball from the
pool of parked balls (``pushes.launch``) when ``ball_throws`` counts a new click, and the
page's run-level buttons (``Pause``, ``Reset``, ``Follow camera``, ``Save replay``, ``Stop``).
"""

import dataclasses
import json
import math
import sys
import time as wallclock
from collections import deque
from pathlib import Path
from typing import IO

import numpy as np
from pydrake.geometry import Meshcat, MeshcatParams
from pydrake.systems.analysis import Simulator

from hydrowalk.builder import BuiltDiagram, build_diagram
from hydrowalk.environment import Environment
from hydrowalk.live.controls import LiveControls, LiveControlsSystem
from hydrowalk.metrics import character_frame_velocity
from hydrowalk.pushes import DIRECTIONS, Push, launch
from hydrowalk.runner import place_at_start, start_velocity, warm_up
from hydrowalk.scenario import Scenario
from hydrowalk.viz.follow_camera import FollowCamera

PAUSE, RESET, FOLLOW, SAVE, STOP = "Pause", "Reset", "Follow camera", "Save replay", "Stop"
BUTTON_KEYS = {PAUSE: "Space", RESET: "KeyR", FOLLOW: "KeyC", SAVE: "KeyO", STOP: "Escape"}
FRAME = 1.0 / 32.0
"""Simulated time advanced between two looks at the page [s]."""
DRAW_RATE = 10.0
"""At most this many page updates per wall-clock second: a browser without a GPU (headless
Chromium renders on the CPU) falls behind, and stops answering, when every simulated frame
of a fast run is drawn."""
BALL = Push(time=math.inf, mass=5.0, radius=0.1, direction="front", target="torso", launch_distance=1.0)
"""The thrown ball (5 kg, 10 cm radius, from 1 m away, aimed at the torso); its speed is the slider's."""
LOG_FIELDS = (
    "time", "step", "target_sagittal_speed", "target_coronal_speed", "step_sagittal_speed", "step_coronal_speed",
    "water_height", "density", "viscosity", "balls_thrown", "recovery_steps", "status", "real_time_rate",
)  # fmt: skip


def open_meshcat(port: int | None, tries: int = 100) -> Meshcat:
    """Meshcat on ``port``, else on the next free port above it (any free port in 7000-7999 when None)."""
    if port is None:
        return Meshcat()
    for candidate in range(port, min(port + tries, 65536)):
        try:
            return Meshcat(MeshcatParams(port=candidate))
        except RuntimeError:
            continue
    raise RuntimeError(f"no free port in {port}-{port + tries - 1}")


@dataclasses.dataclass
class LiveOptions:
    """How a live run is paced and what it writes."""

    rate: float = 1.0
    """Simulated seconds per wall-clock second; 0 = as fast as possible."""
    duration: float = math.inf
    """Simulated time after which the run stops, over all resets [s]."""
    balls: int = 8
    """Balls in the pool; a throw when all are out reuses the one thrown longest ago."""
    replay_dir: Path = Path("out")
    """Where ``Save replay`` writes its HTML."""


class LiveSimulation:
    """One live run: the diagram, its simulator, and the page's run-level controls."""

    def __init__(
        self,
        scenario: Scenario,
        environment: Environment,
        meshcat: Meshcat,
        options: LiveOptions | None = None,
        log: IO[str] | None = None,
        recorder: Meshcat | None = None,
        out: IO[str] = sys.stderr,
    ) -> None:
        self.options = options or LiveOptions()
        self.meshcat = meshcat
        self.recorder = recorder
        self._log = log
        self._out = out
        if not any(isinstance(b, LiveControls) for b in scenario.blocks.values()):
            scenario.blocks["controls"] = LiveControls()
        environment = dataclasses.replace(environment, pushes=[dataclasses.replace(BALL) for _ in range(self.options.balls)])
        self.built: BuiltDiagram = build_diagram(scenario, environment, meshcat, recorder=recorder, view_period=1e6)
        self.scenario, self.environment = scenario, environment
        self.controls: LiveControlsSystem = next(s for s in self.built.blocks.values() if isinstance(s, LiveControlsSystem))
        diagram = self.built.diagram
        self.cameras = [s for s in diagram.GetSystems() if isinstance(s, FollowCamera)]
        self._views = [s for s in diagram.GetSystems() if s.get_name() in ("meshcat_visualizer", "follow_camera", "water_visual")]
        self._drawn, self._drawn_time = -math.inf, math.nan
        self.liquid = next((s for s in self.built.blocks.values() if s.HasOutputPort("liquid_state")), None)
        self.gait = next((s for s in self.built.blocks.values() if s.HasOutputPort("gait_phase")), None)
        self.simulator = Simulator(diagram)
        self.context = self.simulator.get_mutable_context()
        self._default_context = diagram.CreateDefaultContext()
        self.plant_context = self.built.plant.GetMyMutableContextFromRoot(self.context)
        for label, key in BUTTON_KEYS.items():
            if label in meshcat.GetButtonNames():
                meshcat.DeleteButton(label)
            meshcat.AddButton(label, key)
        self._clicks = {label: meshcat.GetButtonClicks(label) for label in BUTTON_KEYS}
        self._readout: list[str] = []
        self._rate_row = ""
        self.total_time = 0.0
        self.real_time_rate = math.nan
        self.paused = False
        self.stopped = False
        self.saved: list[Path] = []
        self._warned_slow = False
        self._rates: deque[tuple[float, float]] = deque(maxlen=256)
        self.reset()
        warm_up(self.built, self.context)  # compiles the numba kernels here, not in the first frames

    # ----- run state ------------------------------------------------------------------

    def reset(self) -> None:
        """Start again from the diagram's start state, with the sliders' current values."""
        built, scenario = self.built, self.scenario
        self.context.SetTimeStateAndParametersFrom(self._default_context)
        # The start a run at the sliders' speed would have: the walk-in's speed, if the diagram has one.
        sliders = dataclasses.replace(scenario.target, sagittal_speed=float(self.controls.slider_values()[0]))
        place_at_start(built, self.plant_context, scenario, start_velocity(dataclasses.replace(scenario, target=sliders)))
        built.telemetry.reset()
        for camera in self.cameras:
            camera.reset()
        if self.recorder is not None:
            self.recorder.DeleteRecording()
            self.recorder.StartRecording(set_visualizations_while_recording=False)
        self.status, self.reason = "ok", ""
        self.step_index = None
        self.step_speed = (math.nan, math.nan)
        self.recovery_steps = 0
        self._recovering = False
        self.balls_thrown = 0
        self._launched = np.zeros(4)
        self._ball_order: deque[int] = deque(range(len(built.balls)))
        self.simulator.Initialize()
        self._anchor: tuple[float, float] | None = None
        self.draw(force=True)

    @property
    def time(self) -> float:
        return float(self.context.get_time())

    def target(self) -> np.ndarray:
        return self.controls.GetOutputPort("target").Eval(self.controls.GetMyContextFromRoot(self.context))

    def liquid_state(self) -> np.ndarray:
        system = self.liquid or self.controls
        port = "liquid_state" if self.liquid is not None else "liquid_parameters"
        return system.GetOutputPort(port).Eval(system.GetMyContextFromRoot(self.context))

    # ----- one frame ------------------------------------------------------------------

    def advance(self, dt: float = FRAME) -> None:
        """Simulate ``dt`` (unless paused or fallen), throw requested balls, log finished steps."""
        if self.paused or self.status != "ok":
            return
        t0 = self.time
        try:
            self.simulator.AdvanceTo(t0 + dt)
        except (RuntimeError, FloatingPointError) as e:
            text = str(e).splitlines()[0] if str(e) else type(e).__name__
            self._fail("diverged", f"simulation failed: {text}")
        self.total_time += self.time - t0
        self._throw_requested_balls()
        self._collect_steps()
        status = self.built.telemetry.status
        if self.status == "ok" and status.status != "ok":
            self._fail(status.status, status.reason)

    def _fail(self, status: str, reason: str) -> None:
        self.status, self.reason = status, reason
        self._write_log(self.step_index or 0, *self.step_speed)
        print(f"hydrowalk live: {status} at {self.time:.2f} s: {reason} (Reset starts again)", file=self._out, flush=True)

    def _throw_requested_balls(self) -> None:
        throws = self.controls.GetOutputPort("ball_throws").Eval(self.controls.GetMyContextFromRoot(self.context))
        built = self.built
        for k, direction in enumerate(DIRECTIONS):
            while self._launched[k] < throws[k]:
                self._launched[k] += 1
                index = self._ball_order.popleft()
                self._ball_order.append(index)
                ball = built.balls[index]
                ball.push = dataclasses.replace(BALL, speed=float(throws[4]), direction=direction, time=self.time)
                heading = _heading(built.plant.EvalBodyPoseInWorld(self.plant_context, built.model.root))
                launch(built.plant, self.plant_context, ball, built.model.bodies[ball.push.target], heading)
                self.balls_thrown += 1

    def _collect_steps(self) -> None:
        """Log every gait step that ended in the frame: its mean character-frame COM speeds."""
        rows = self.built.telemetry.rows
        if "gait_phase" not in rows or not rows["gait_phase"]:
            return
        n = len(rows["time"])
        steps = np.array([g[2] for g in rows["gait_phase"][:n]])
        recovery = np.array([r[0] for r in rows.get("recovery", [])[:n]]) > 0.5 if "recovery" in rows else np.zeros(n, bool)
        for flag in recovery:
            if flag and not self._recovering:
                self.recovery_steps += 1
            self._recovering = bool(flag)
        if self.step_index is None:
            self.step_index = int(steps[0])
        ends = np.flatnonzero(np.diff(steps) != 0) + 1
        start = 0
        for end in ends:
            sag, cor = character_frame_velocity(np.array(rows["com_velocity"][start:end]), np.array(rows["heading"][start:end]))
            self.step_speed = (float(np.mean(sag)), float(np.mean(cor)))
            self.step_index = int(steps[end])
            self._write_log(self.step_index, *self.step_speed)
            start = end
        # Keep only the step under way (every channel has one row per sample).
        for key in list(rows):
            rows[key] = rows[key][start:] if len(rows[key]) == n else []

    def _write_log(self, step: int, sagittal: float, coronal: float) -> None:
        if self._log is None:
            return
        target, liquid = self.target(), self.liquid_state()
        values = (
            self.time, step, target[0], target[1], sagittal, coronal, liquid[0], liquid[1], liquid[2],
            self.balls_thrown, self.recovery_steps, self.status, self.real_time_rate,
        )  # fmt: skip
        line = {k: (_number(v) if not isinstance(v, str) else v) for k, v in zip(LOG_FIELDS, values, strict=True)}
        if self.status != "ok":
            line["reason"] = self.reason
        self._log.write(json.dumps(line) + "\n")
        self._log.flush()

    # ----- the page ---------------------------------------------------------------------

    def poll_buttons(self) -> None:
        """Act on clicks of the run-level buttons since the last poll."""
        for label in BUTTON_KEYS:
            clicks = self.meshcat.GetButtonClicks(label)
            pressed = clicks - self._clicks[label]
            self._clicks[label] = clicks
            for _ in range(pressed):
                if label == PAUSE:
                    self.paused = not self.paused
                    self._anchor = None
                elif label == RESET:
                    self.reset()
                elif label == FOLLOW:
                    for camera in self.cameras:
                        camera.enabled = not camera.enabled
                elif label == SAVE:
                    print(f"saved replay: {self.save_replay()}", file=self._out, flush=True)
                elif label == STOP:
                    self.stopped = True

    def save_replay(self, path: Path | None = None) -> Path:
        """Write a self-contained HTML of the run since the last reset and return its path."""
        view = self.recorder or self.meshcat
        view.PublishRecording()
        if path is None:
            stamp = wallclock.strftime("%Y%m%d-%H%M%S")
            path = self.options.replay_dir / f"live-{stamp}-{len(self.saved) + 1}.html"
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(path.suffix + ".part")
        tmp.write_text(view.StaticHtml())
        tmp.replace(path)
        self.saved.append(path)
        return path

    def draw(self, force: bool = False) -> None:
        """Update the page's scene (at most ``DRAW_RATE`` times a wall-clock second unless ``force``)."""
        now = wallclock.perf_counter()
        if not force and (now - self._drawn < 1.0 / DRAW_RATE or self.time == self._drawn_time):
            return  # too soon, or nothing moved (paused, fallen): a still page costs the browser nothing
        self._drawn, self._drawn_time = now, self.time
        for system in self._views:
            system.ForcedPublish(system.GetMyContextFromRoot(self.context))

    def update_readout(self) -> None:
        """The readout rows under the controls (each a button that does nothing).

        Meshcat has no text control and a control's label is its name, so a row that changes is
        deleted and added again, which puts it last: the rows from the first changed one down are
        replaced, the others stay. The rows are ordered from the least often changed (status,
        water) to the most (the real-time rate), and a run that does not advance (paused, fallen)
        holds its rate row, so a still page gets no updates at all."""
        target, liquid = self.target(), self.liquid_state()
        status = "paused" if self.paused else self.status
        if self.status != "ok":
            status = f"{self.status}: {self.reason[:60]} (Reset: R)"
        requested = f"{self.options.rate:g}x" if self.options.rate > 0 else "max"
        if (not self.paused and self.status == "ok") or not self._readout:
            self._rate_row = f"Real time {_fmt(self.real_time_rate)}x (asked {requested}), t {self.time:.1f} s"
        rows = [
            f"Status: {status}",
            f"Water {liquid[0]:.2f} m, {liquid[1]:.0f} kg/m^3, viscosity {liquid[2]:.2f}",
            f"Speed {_fmt(self.step_speed[0])} of {target[0]:.2f} m/s, side {_fmt(self.step_speed[1])} of {target[1]:.2f}",
            f"Steps {self.step_index or 0}, recovery {self.recovery_steps}, balls {self.balls_thrown}",
            self._rate_row,
        ]
        first = next((i for i, (old, new) in enumerate(zip(self._readout, rows, strict=False)) if old != new), len(self._readout))
        if first == len(rows):
            return
        for label in self._readout[first:]:
            self.meshcat.DeleteButton(label)
        for label in rows[first:]:
            self.meshcat.AddButton(label)
        self._readout = rows
        if math.isfinite(self.real_time_rate) and not self.paused and self.status == "ok":
            self.meshcat.SetRealtimeRate(self.real_time_rate)

    # ----- pacing -----------------------------------------------------------------------

    def pace(self) -> None:
        """Sleep so that simulated time runs at ``rate`` x wall time; never catch up on lost time."""
        now = wallclock.perf_counter()
        self._rates.append((now, self.total_time))
        while len(self._rates) > 2 and now - self._rates[0][0] > 3.0:
            self._rates.popleft()
        if len(self._rates) > 1 and now > self._rates[0][0]:
            self.real_time_rate = (self._rates[-1][1] - self._rates[0][1]) / (now - self._rates[0][0])
        rate = self.options.rate
        if rate <= 0 or self.paused or self.status != "ok":
            self._anchor = None
            return
        if self._anchor is None:
            self._anchor = (now, self.total_time)
            return
        due = self._anchor[0] + (self.total_time - self._anchor[1]) / rate
        if due > now:
            wallclock.sleep(due - now)
        elif now - due > 0.25:  # behind: re-anchor instead of running fast to catch up
            self._anchor = (now, self.total_time)
            if not self._warned_slow and self.total_time > 3.0 and self.real_time_rate < 0.9 * rate:
                self._warned_slow = True
                print(
                    f"hydrowalk live: this machine keeps up only {self.real_time_rate:.2f}x real time (asked {rate:g}x);"
                    " the page shows the achieved rate",
                    file=self._out,
                    flush=True,
                )

    def run(self) -> None:
        """Frames until Stop, Ctrl-C or ``options.duration`` of simulated time."""
        last_readout = -math.inf
        try:
            while not self.stopped and self.total_time < self.options.duration - 1e-9:
                self.poll_buttons()
                if self.paused or self.status != "ok":
                    wallclock.sleep(0.05)
                else:
                    self.advance(min(FRAME, self.options.duration - self.total_time))
                self.draw()
                self.pace()
                now = wallclock.perf_counter()
                if now - last_readout > 0.5:
                    self.update_readout()
                    last_readout = now
        except KeyboardInterrupt:
            pass
        self.update_readout()


def _heading(X_WP) -> float:
    R = X_WP.rotation().matrix()
    return math.atan2(R[1, 0], R[0, 0])


def serve(
    scenario: Scenario,
    environment: Environment,
    port: int | None = None,
    rate: float = 1.0,
    duration: float | None = None,
    log_path: str | None = None,
) -> int:
    """``hydrowalk live``: serve the page, run until Stop, Ctrl-C or ``duration``; exit status 0."""
    import logging

    drake_log = logging.getLogger("drake")
    level = drake_log.level
    drake_log.setLevel(logging.WARNING)  # the URL line below is the first thing printed
    try:
        meshcat = open_meshcat(port)
        recorder = Meshcat(MeshcatParams(port=0))  # for replays only: no browser watches it
    finally:
        drake_log.setLevel(level)
    print(f"meshcat: {meshcat.web_url()}", flush=True)
    log = None
    if log_path:
        Path(log_path).parent.mkdir(parents=True, exist_ok=True)
        log = open(log_path, "w", encoding="utf-8")
    options = LiveOptions(rate=rate, duration=math.inf if duration is None else duration)
    try:
        simulation = LiveSimulation(scenario, environment, meshcat, options, log, recorder, out=sys.stdout)
        print(
            f"hydrowalk live: {scenario.name or 'diagram'} in {environment.name or 'environment'}, {options.balls} balls in the pool;"
            " Stop, Escape or Ctrl-C to end",
            flush=True,
        )
        simulation.run()
        print(f"hydrowalk live: stopped at {simulation.total_time:.2f} s simulated ({simulation.real_time_rate:.2f}x real time)", flush=True)
    finally:
        if log is not None:
            log.close()
    return 0


def _number(v: float | int) -> float | int | None:
    if isinstance(v, (int, np.integer)):
        return int(v)
    v = float(v)
    return v if math.isfinite(v) else None


def _fmt(v: float) -> str:
    return f"{v:.2f}" if math.isfinite(v) else "-"
