"""Run a scenario: build, simulate with progress, collect metrics, never a traceback."""

import dataclasses
import math
import sys
import time as wallclock
from collections.abc import Callable
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.systems.analysis import ApplySimulatorConfig, Simulator
from pydrake.systems.framework import Context

import hydrowalk
from hydrowalk.builder import BuiltDiagram, build_diagram
from hydrowalk.environment import Environment
from hydrowalk.liquid.surface import LiquidTimeline
from hydrowalk.metrics import compute_metrics, liquid_settling, push_metrics
from hydrowalk.model.poses import set_start_state
from hydrowalk.pushes import launch, park_balls
from hydrowalk.scenario import Scenario
from hydrowalk.targets import commanded_target, target_at


@dataclasses.dataclass
class RunResult:
    metrics: dict
    logs: dict[str, np.ndarray]
    built: BuiltDiagram


def drake_version() -> str:
    try:
        return version("drake")
    except PackageNotFoundError:
        return "unknown"


def liquid_at_start(env: Environment) -> dict:
    """The liquid in force at t = 0 (a schedule change at 0 s included) and the schedule beside it:
    ``water_height`` is the highest surface above the floor [m], ``liquid_schedule`` lists the
    values in force after each change."""
    timeline = LiquidTimeline(env.liquid)
    height, density, viscosity = timeline.state_at(0.0)
    return {
        "water_height": timeline.max_surface(height),
        "density": density,
        "viscosity": viscosity,
        "liquid_schedule": [
            {"time": t, "water_height": timeline.max_surface(h), "density": rho, "viscosity": mu}
            for t, (h, rho, mu) in zip(timeline.times, timeline.states, strict=True)
        ],
    }


def start_velocity(scenario: Scenario) -> float:
    """The forward velocity every body starts with [m/s]: the target's first speed (the walk-in's,
    ``start.approach_speed``, if set) with ``start.at_target_speed``, else ``start.sagittal_velocity``."""
    start = scenario.start
    if not start.at_target_speed:
        return float(start.sagittal_velocity)
    return float(start.approach_speed if start.approach_speed is not None else scenario.target.sagittal_speed)


def place_at_start(built: BuiltDiagram, plant_context: Context, scenario: Scenario, sagittal_velocity: float) -> None:
    """Put the character in ``scenario``'s start state moving at ``sagittal_velocity`` [m/s], and park the balls."""
    start = scenario.start
    set_start_state(
        built.plant, plant_context, built.model, start.pose, start.x, sagittal_velocity, start.joint_noise, scenario.seed,
        start.stance_foot_at_rest,
    )
    park_balls(built.plant, plant_context, built.balls)


def make_simulator(built: BuiltDiagram) -> Simulator:
    """A Simulator of the built diagram set up by the scenario's ``simulator`` (Drake's SimulatorConfig)."""
    simulator = Simulator(built.diagram)
    ApplySimulatorConfig(built.scenario.simulator, simulator)
    return simulator


def simulator_at_start(built: BuiltDiagram, scenario: Scenario, initialize: bool = True) -> Simulator:
    """A simulator of ``built`` with the character in ``scenario``'s start state and the telemetry cleared.

    With ``initialize`` it is also initialised and warmed up (:func:`initialize_simulator`), ready to advance."""
    simulator = make_simulator(built)
    plant_context = built.plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    place_at_start(built, plant_context, scenario, start_velocity(scenario))
    built.telemetry.reset()
    if initialize:
        initialize_simulator(built, simulator)
    return simulator


def initialize_simulator(built: BuiltDiagram, simulator: Simulator) -> None:
    """Initialise ``simulator`` and evaluate every block once (:func:`warm_up`), as every run does before its timed loop."""
    simulator.Initialize()
    warm_up(built, simulator.get_mutable_context())


def run_scenario(
    scenario: Scenario,
    environment: Environment,
    meshcat: Meshcat | None = None,
    record: bool = False,
    progress: bool = True,
    built: BuiltDiagram | None = None,
    stop_when: Callable[[BuiltDiagram], bool] | None = None,
) -> RunResult:
    """Simulate ``scenario`` for its duration (or until a fall) and return metrics and logs.

    ``stop_when(built)``, asked after every 0.25 s of simulation, ends an ``ok`` run early when it
    returns true (the optimizer stops once its evaluation window is logged).
    """
    built = built or build_diagram(scenario, environment, meshcat)
    simulator = simulator_at_start(built, scenario, initialize=False)
    context = simulator.get_mutable_context()
    plant_context = built.plant.GetMyMutableContextFromRoot(context)
    pending = sorted(built.balls, key=lambda b: b.push.time)
    pushes: list[dict] = []
    visualizer = _visualizer(built)
    if record and visualizer is not None:
        visualizer.StartRecording(False)
    status, reason, fall_time = "ok", "", None
    wall = 0.0
    bar = _progress_bar(scenario.duration, progress)
    try:
        initialize_simulator(built, simulator)
        chunk = 0.25
        t0 = wallclock.perf_counter()
        while context.get_time() < scenario.duration - 1e-9:
            target = min(context.get_time() + chunk, scenario.duration)
            if pending and pending[0].push.time <= target:
                target = max(pending[0].push.time, context.get_time())
            sim_status = simulator.AdvanceTo(target)
            if pending and context.get_time() >= pending[0].push.time - 1e-12 and sim_status.succeeded() and built.telemetry.status.status == "ok":
                ball = pending.pop(0)
                heading = _heading(built.plant.EvalBodyPoseInWorld(plant_context, built.model.root))
                pushes.append(launch(built.plant, plant_context, ball, built.model.bodies[ball.push.target], heading))
            if bar is not None:
                elapsed = wallclock.perf_counter() - t0
                bar.update(context.get_time() - bar.n)
                bar.set_postfix_str(f"{context.get_time() / max(elapsed, 1e-9):.2f}x real time")
            if sim_status.reason() == sim_status.ReturnReason.kReachedTerminationCondition:
                break
            if stop_when is not None and stop_when(built):
                break
        wall = wallclock.perf_counter() - t0
    except (RuntimeError, FloatingPointError) as e:
        # Drake's solvers raise RuntimeError when the state blows up (e.g. "factorization not ready").
        wall = wallclock.perf_counter() - t0 if "t0" in locals() else 0.0
        status, reason = "diverged", f"simulation failed: {_first_line(e)}"
        fall_time = context.get_time()
    except KeyboardInterrupt:
        wall = wallclock.perf_counter() - t0 if "t0" in locals() else 0.0
        status, reason = "interrupted", "stopped by the user (Ctrl-C)"
        fall_time = context.get_time()
    except Exception as e:  # a block's bug ends the run with a status, not a traceback
        wall = wallclock.perf_counter() - t0 if "t0" in locals() else 0.0
        status, reason = "error", f"{type(e).__name__} in a block: {_first_line(e)}"
        fall_time = context.get_time()
    finally:
        if bar is not None:
            bar.close()
    if status == "ok" and built.telemetry.status.status != "ok":
        status, reason, fall_time = built.telemetry.status.status, built.telemetry.status.reason, built.telemetry.status.time
    if record and visualizer is not None:
        visualizer.StopRecording()
        visualizer.PublishRecording()
    logs = built.telemetry.arrays()
    sim_time = float(context.get_time())
    target = commanded_target(scenario)
    final_target = target_at(target, scenario.duration)
    metrics: dict = {
        "status": status,
        "fell": status == "fell",
        "fall_time": fall_time if status != "ok" else None,
        "reason": reason,
        "sim_time": sim_time,
        "wall_time": wall,
        "real_time_factor": sim_time / wall if wall > 0 else math.nan,
        # The targets in force at the end: with a schedule, the speeds the run settled to.
        "target_sagittal_speed": float(final_target[0]),
        "target_coronal_speed": float(final_target[1]),
    }
    metrics.update(compute_metrics(logs, target, scenario.fall.check_period))
    metrics.update(push_metrics(logs, target, pushes))
    liquid = environment.liquid
    metrics["liquid_settling"] = liquid_settling(logs, [c.time for c in liquid.schedule])
    metrics.update(
        {
            **liquid_at_start(environment),
            "environment": environment.name,
            "diagram": scenario.name or Path(getattr(scenario, "source", "")).stem,
            "seed": scenario.seed,
            "duration": scenario.duration,
            "time_step": scenario.plant.time_step,
            "hydrowalk_version": hydrowalk.__version__,
            "drake_version": drake_version(),
        }
    )
    order = ["status", "fell", "fall_time"]
    metrics = {k: _jsonable(metrics[k]) for k in order + [k for k in metrics if k not in order]}
    return RunResult(metrics, logs, built)


def warm_up(built: BuiltDiagram, context) -> None:
    """Evaluate every block's outputs once in ``context`` before the timed loop, then call the
    ``warm_up(context)`` of each block that has one.

    The first evaluation of a numba kernel compiles it (or loads it from numba's disk cache),
    which would otherwise land in the first simulated tick and in the run's wall time. The
    values computed are the ones the first step computes anyway (Drake's caches hold them
    until the state changes), so the run itself is unchanged. A block's ``warm_up`` runs the
    kernels its outputs do not reach (its state update's, a branch's) on scratch copies of its
    state, writing nothing the run reads."""
    for system in built.blocks.values():
        system_context = system.GetMyContextFromRoot(context)
        for i in range(system.num_output_ports()):
            system.get_output_port(i).Eval(system_context)
    for system in built.blocks.values():
        block_warm_up = getattr(system, "warm_up", None)
        if block_warm_up is not None:
            block_warm_up(system.GetMyContextFromRoot(context))


def _first_line(e: BaseException) -> str:
    return str(e).splitlines()[0] if str(e) else type(e).__name__


def _heading(X_WP) -> float:
    R = X_WP.rotation().matrix()
    return math.atan2(R[1, 0], R[0, 0])


def _jsonable(v):
    if isinstance(v, (np.floating, np.integer)):
        v = v.item()
    if isinstance(v, float) and (math.isnan(v) or math.isinf(v)):
        return None
    return v


def _visualizer(built: BuiltDiagram):
    from pydrake.geometry import MeshcatVisualizer

    for system in built.diagram.GetSystems():
        if isinstance(system, MeshcatVisualizer):
            return system
    return None


def _progress_bar(duration: float, enabled: bool):
    if not enabled or duration < 3.0:
        return None
    from tqdm import tqdm

    return tqdm(total=duration, unit="s sim", file=sys.stderr, mininterval=1.0, bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} s {postfix}")
