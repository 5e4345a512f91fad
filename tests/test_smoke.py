"""Every shipped diagram simulated for 0.5 s in every environment it can use: no exception, a
finite state, no divergence.

A diagram without a liquid block can use only environments without liquid (in the others it
would walk as on dry ground, which the dry run covers). Diagrams that share one controller (the
same blocks, reference controllers, plant, start and target) are one system in a given
environment: the first of them runs in every environment, the others in their own.
"""

from pathlib import Path

import numpy as np
import pytest

from hydrowalk.environment import Environment, load_environment
from hydrowalk.runner import run_scenario
from hydrowalk.scenario import config_values, load_scenario, resolve_resource

ROOT = Path(__file__).resolve().parents[1]
DIAGRAMS = sorted((ROOT / "diagrams").glob("*.yaml"))
ENVIRONMENTS = sorted((ROOT / "environments").glob("*.yaml"))
SMOKE_TIME = 0.5


def has_liquid(env: Environment) -> bool:
    liquid = env.liquid
    return liquid.height > 0 or bool(liquid.profile) or any(c.height for c in liquid.schedule if getattr(c, "height", None) is not None)


def controller_key(scenario) -> str:
    return repr((scenario.blocks, scenario.controllers, config_values(scenario.plant), scenario.start, scenario.target))


def smoke_matrix() -> list[tuple[Path, Path]]:
    cells, seen = [], set()
    for diagram in DIAGRAMS:
        scenario = load_scenario(diagram)
        own = resolve_resource(scenario.environment, "environments", relative_to=diagram).resolve()
        key = controller_key(scenario)
        wet = any(type(config).__name__ == "LiquidForces" for config in scenario.blocks.values())
        usable = [e for e in ENVIRONMENTS if wet or not has_liquid(load_environment(e))]
        cells += [(diagram, e) for e in (usable if key not in seen else [e for e in usable if e.resolve() == own])]
        seen.add(key)
    return cells


MATRIX = smoke_matrix()


def test_the_matrix_covers_every_diagram_and_environment():
    assert {d for d, _ in MATRIX} == set(DIAGRAMS)
    assert {e for _, e in MATRIX} == set(ENVIRONMENTS)
    paper = ROOT / "diagrams" / "paper.yaml"
    assert {e for d, e in MATRIX if d == paper} == set(ENVIRONMENTS)


@pytest.mark.parametrize("diagram, environment", MATRIX, ids=[f"{d.stem}-{e.stem}" for d, e in MATRIX])
def test_simulates_half_a_second(diagram, environment):
    scenario = load_scenario(diagram, [f"duration: {SMOKE_TIME}"])
    result = run_scenario(scenario, load_environment(environment), progress=False)
    m = result.metrics
    assert m["status"] in ("ok", "fell"), (m["status"], m.get("reason"))
    assert m["sim_time"] == pytest.approx(SMOKE_TIME, abs=1e-6)
    names = {s.get_name() for s in result.built.diagram.GetSystems()}
    assert {"plant", "scene_graph", "telemetry", "targets"} | set(scenario.blocks) <= names
    assert result.logs["time"][-1] >= SMOKE_TIME - 0.02
    # The state and what the controller applied (foot centres of pressure are NaN by design while a foot is unloaded).
    for key in ("com", "com_velocity", "pelvis", "feet", "joint_positions", "joint_velocities", "applied_generalized_force"):
        assert np.all(np.isfinite(result.logs[key])), key
