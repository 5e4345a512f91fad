"""One run of the random envelope, set up for the logging tools in this folder.

``hydrowalk envelope --random N --rng-seed S`` draws run I's condition from ``(S, I)`` alone;
these functions rebuild that run (its diagram overlays, environment, seed and ball) so that a tool
can log it at any period, with extra ``--set`` overlays for a trial.
"""

import argparse
from pathlib import Path

from hydrowalk.bench.envelope import random_cell, sample_condition
from hydrowalk.builder import build_diagram
from hydrowalk.environment import load_environment
from hydrowalk.runner import simulator_at_start
from hydrowalk.scenario import load_scenario, resolve_resource


def add_run_arguments(parser: argparse.ArgumentParser, duration: float) -> None:
    """``--rng-seed``, ``--index``, ``--duration`` (default ``duration`` s), ``--set`` and ``--out``."""
    parser.add_argument("--rng-seed", type=int, required=True)
    parser.add_argument("--index", type=int, required=True)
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
