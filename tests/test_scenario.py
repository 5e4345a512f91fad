"""Typed YAML: every shipped file loads; every kind of bad input gets one clear line."""

from pathlib import Path

import pytest

from hydrowalk.environment import Environment, load_environment
from hydrowalk.errors import ConfigError
from hydrowalk.registry import REGISTRY
from hydrowalk.scenario import list_resources, load_scenario, resolve_resource

ROOT = Path(__file__).resolve().parents[1]
DIAGRAMS = sorted((ROOT / "diagrams").glob("*.yaml"))
ENVIRONMENTS = sorted((ROOT / "environments").glob("*.yaml"))


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.parametrize("path", DIAGRAMS, ids=lambda p: p.stem)
def test_every_diagram_loads(path):
    scenario = load_scenario(path)
    assert scenario.blocks
    for config in scenario.blocks.values():
        assert type(config).__name__ in REGISTRY.tags()


@pytest.mark.parametrize("path", ENVIRONMENTS, ids=lambda p: p.stem)
def test_every_environment_loads(path):
    env = load_environment(path)
    assert isinstance(env, Environment)
    assert env.name, f"{path} needs a name"


def test_names_resolve_to_shipped_files():
    assert resolve_resource("standing", "diagrams").name == "standing.yaml"
    assert {p.stem for p in list_resources("diagrams")} >= {"standing", "demo"}


def test_overlay_changes_only_the_named_keys():
    s = load_scenario("standing", ["target: {sagittal_speed: 0.7}", "duration: 3"])
    assert s.target.sagittal_speed == 0.7
    assert s.target.coronal_speed == 0.0  # untouched sibling key keeps its default
    assert s.duration == 3.0
    assert type(s.blocks["controller"]).__name__ == "StandingPd"


def test_overlay_merges_into_a_tagged_block():
    s = load_scenario("standing", ["blocks: {controller: {pose: standing}}"])
    assert type(s.blocks["controller"]).__name__ == "StandingPd"


BAD_DIAGRAMS = [
    ("duratoin: 3\nblocks: {c: !StandingPd {}}", ["duratoin", "unknown key", "allowed keys", "duration"]),
    ("duration: soon\nblocks: {c: !StandingPd {}}", ["duration", "expected a number", "soon"]),
    ("blocks: {c: !StandingPid {}}", ["blocks.c", "!StandingPid", "!StandingPd"]),
    ("blocks: {c: {pose: standing}}", ["blocks.c", "tag", "!StandingPd"]),
    ("blocks: {c: !StandingPd {kp: 3}}", ["blocks.c.kp", "unknown key", "pose"]),
    ("blocks: {c: !StandingPd {pose: sitting}}", ["pose", "sitting", "standing"]),
    ("plant: {discrete_contact_approximation: tamsi}\nblocks: {c: !StandingPd {}}", ["discrete_contact_approximation", "tamsi", "lagged"]),
    ("target: {sagittal_speed: .nan}\nblocks: {c: !StandingPd {}}", ["target.sagittal_speed", "nan"]),
    ("blocks: {c: !StandingPd {}\n", ["YAML syntax error", "line"]),
    ("duration: 3", ["blocks", "no blocks"]),
    ("start: {pose: cartwheel}\nblocks: {c: !StandingPd {}}", ["start.pose", "cartwheel", "standing"]),
    ("start: {sagittal_velocity: .nan}\nblocks: {c: !StandingPd {}}", ["start.sagittal_velocity", "nan"]),
    ("start: {at_target_speed: sometimes}\nblocks: {c: !StandingPd {}}", ["start.at_target_speed", "sometimes"]),
]


@pytest.mark.parametrize("text,needles", BAD_DIAGRAMS)
def test_bad_diagram_gives_one_line_naming_file_and_key(tmp_path, text, needles):
    path = write(tmp_path, "bad.yaml", text)
    with pytest.raises(ConfigError) as info:
        scenario = load_scenario(path)
        # Some problems only show when the block is built (the pose name, say).
        from hydrowalk.builder import build_diagram

        build_diagram(scenario, Environment(name="dry"))
    message = str(info.value)
    assert "\n" not in message
    assert str(path) in message
    for needle in needles:
        assert needle in message, message


BAD_ENVIRONMENTS = [
    ("liquid: {density: -3}", ["liquid.density", "-3", ">= 0"]),
    ("liquid: {viscosity: -1}", ["liquid.viscosity", ">= 0"]),
    ("liquid: {height: .nan}", ["liquid.height", "nan"]),
    ("liquid: {hieght: 0.5}", ["liquid.hieght", "unknown key", "height"]),
    ("liquid: {profile: [[0, 0.2], [0, 0.5]]}", ["liquid.profile[1]", "greater"]),
    ("liquid: {schedule: [{time: 5}, {time: 2}]}", ["liquid.schedule[1].time", "time order"]),
    ("ground: {friction: wet}", ["ground.friction", "expected a number", "wet"]),
]


@pytest.mark.parametrize("text,needles", BAD_ENVIRONMENTS)
def test_bad_environment_gives_one_line(tmp_path, text, needles):
    path = write(tmp_path, "env.yaml", text)
    with pytest.raises(ConfigError) as info:
        load_environment(path)
    message = str(info.value)
    assert "\n" not in message and str(path) in message
    for needle in needles:
        assert needle in message, message


def test_missing_files_list_what_exists():
    with pytest.raises(ConfigError) as info:
        resolve_resource("no_such_pool", "environments")
    assert "available environments" in str(info.value)
    with pytest.raises(ConfigError) as info:
        load_scenario("no_such_diagram")
    assert "standing" in str(info.value)


def test_exponent_numbers_load_as_numbers():
    s = load_scenario("standing", ["plant: {time_step: 1e-3}"])
    assert s.plant.time_step == 1e-3
