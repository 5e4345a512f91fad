"""One run of the random envelope, set up for the logging tools in this folder.

``hydrowalk envelope --random N --rng-seed S`` draws run I's condition from ``(S, I)`` alone;
these functions rebuild that run (its diagram overlays, environment, seed and ball) so that a tool
can log it at any period, with extra ``--set`` overlays for a trial.
"""

import argparse
from pathlib import Path
from types import SimpleNamespace

from hydrowalk.bench.envelope import random_cell, sample_condition
from hydrowalk.builder import build_diagram
from hydrowalk.environment import load_environment
from hydrowalk.runner import simulator_at_start
from hydrowalk.scenario import load_scenario, resolve_resource


def add_run_arguments(parser: argparse.ArgumentParser, duration: float, command: bool = False) -> None:
    """``--rng-seed``, ``--index``, ``--duration`` (default ``duration`` s), ``--set`` and ``--out``; with
    ``command`` also ``--diagram``, ``--speed``, ``--water-height`` and ``--seed``, which log the run of
    ``hydrowalk run DIAGRAM --speed V --water-height H --seed S`` in place of a random one."""
    parser.add_argument("--rng-seed", type=int, required=not command)
    parser.add_argument("--index", type=int, required=not command)
    if command:
        parser.add_argument("--diagram", help="log this diagram's run instead of a random one")
        parser.add_argument("--speed", type=float, help="with --diagram: target sagittal speed [m/s]")
        parser.add_argument("--water-height", type=float, help="with --diagram: constant water height [m]")
        parser.add_argument("--seed", type=int, default=0, help="with --diagram: the run's seed (default 0)")
    parser.add_argument("--duration", type=float, default=duration, help=f"simulated time [s] (default {duration:g})")
    parser.add_argument("--set", action="append", default=[], metavar="YAML", help="overlay on the run's diagram (repeatable)")
    parser.add_argument("--out", type=Path, help="JSON file to write")


def random_run(rng_seed: int, index: int, duration: float, overlays: list[str]):
    """Run ``index`` of rng seed ``rng_seed``: (its condition, cell, scenario, environment), cut to ``duration``."""
    condition = sample_condition(rng_seed, index)
    cell = random_cell(condition, "paper")
    scenario = load_scenario(cell.diagram, [*cell.overlays, f"duration: {duration}", f"seed: {cell.seed}", *overlays])
    environment = load_environment(resolve_resource(cell.environment, "environments"), list(cell.environment_overlays))
    return condition, cell, scenario, environment


def command_run(diagram: str, speed: float | None, water_height: float | None, seed: int, duration: float, overlays: list[str]):
    """The run of ``hydrowalk run DIAGRAM --speed V --water-height H --seed S --duration D``: (None, a
    stand-in for the cell with its labels and overlays, scenario, environment)."""
    sets = [*overlays, f"duration: {duration!r}", f"seed: {seed}"]
    if speed is not None:
        sets.append(f"target: {{sagittal_speed: {speed!r}}}")
    scenario = load_scenario(diagram, sets)
    env_sets = [] if water_height is None else [f"liquid: {{height: {water_height!r}, profile: []}}"]
    environment = load_environment(resolve_resource(scenario.environment, "environments", Path(scenario.source)), env_sets)
    labels = (("diagram", diagram), ("speed", speed), ("water_height", water_height), ("seed", seed))
    cell = SimpleNamespace(labels=labels, overlays=sets[len(overlays) :], environment_overlays=env_sets)
    return None, cell, scenario, environment


def started_simulation(scenario, environment):
    """The built diagram and its simulator, at the scenario's start and warmed up as ``hydrowalk run`` does."""
    built = build_diagram(scenario, environment)
    return built, simulator_at_start(built, scenario)


def run_record(command: str, cell, overlays: list[str], metrics: dict) -> dict:
    """The head of a tool's results file: its command (with the ``--set`` overlays), the run's
    condition and overlays, and how the run ended."""
    return {
        "command": command + "".join(f" --set '{o}'" for o in overlays),
        "condition": {key: value for key, value in cell.labels},
        "overlays": [*cell.overlays, *cell.environment_overlays, *overlays],
        "status": metrics["status"],
        "fall_time": metrics["fall_time"],
        "reason": metrics["reason"],
    }
