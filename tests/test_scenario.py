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


def test_drakes_plant_simulator_and_visualization_configs_reach_the_diagram():
    """The scenario embeds Drake's own config structs: a key set in the file reaches the plant and the
    Simulator, the others keep the scenario's defaults (not Drake's)."""
    from pydrake.multibody.plant import DiscreteContactApproximation, MultibodyPlantConfig
    from pydrake.systems.analysis import RungeKutta2Integrator

    from hydrowalk.builder import build_diagram
    from hydrowalk.runner import make_simulator

    default = load_scenario("standing")
    assert isinstance(default.plant, MultibodyPlantConfig)
    assert (default.plant.time_step, default.plant.contact_model, default.plant.use_sampled_output_ports) == (5e-4, "point", False)
    assert default.visualization.publish_period == 1 / 32 and not default.visualization.publish_contacts
    s = load_scenario(
        "standing",
        [
            "plant: {discrete_contact_approximation: sap, contact_surface_representation: triangle}",
            "simulator: {integration_scheme: runge_kutta2, target_realtime_rate: 2.5}",
        ],
    )
    assert (s.plant.time_step, s.plant.contact_model) == (5e-4, "point")
    built = build_diagram(s, Environment())
    assert built.plant.get_discrete_contact_approximation() == DiscreteContactApproximation.kSap
    assert built.plant.time_step() == 5e-4
    simulator = make_simulator(built)
    assert simulator.get_target_realtime_rate() == 2.5
    assert isinstance(simulator.get_integrator(), RungeKutta2Integrator)


BLOCK = "blocks: {c: !StandingPd {}}"


def test_a_diagram_inherits_its_base_and_overrides_key_by_key(tmp_path):
    write(tmp_path, "root.yaml", f"name: root\ndescription: the root\nduration: 7\ntarget: {{sagittal_speed: 0.4, step_width: 0.2}}\n{BLOCK}\n")
    write(tmp_path, "mid.yaml", "base: root.yaml\nname: mid\ntarget: {sagittal_speed: 0.5}\nblocks: {liquid: !LiquidForces {element_size: 0.05}}\n")
    s = load_scenario(write(tmp_path, "leaf.yaml", "base: mid.yaml\nblocks: {liquid: !LiquidForces {drag: false}}\n"))
    assert (s.duration, s.target.sagittal_speed, s.target.step_width) == (7.0, 0.5, 0.2)
    assert (s.name, s.description) == ("", "")  # a file names and describes itself
    assert list(s.blocks) == ["c", "liquid"]
    assert (s.blocks["liquid"].element_size, s.blocks["liquid"].drag) == (0.05, False)  # same tag: field by field


def test_a_block_with_another_tag_replaces_and_null_drops(tmp_path):
    write(tmp_path, "root.yaml", "blocks: {c: !StandingPd {}, liquid: !LiquidForces {element_size: 0.05}}\n")
    s = load_scenario(write(tmp_path, "leaf.yaml", "base: root\nblocks: {liquid: null}\n"))
    assert list(s.blocks) == ["c"]


def test_an_inherited_relative_path_still_names_the_same_file(tmp_path):
    (tmp_path / "envs").mkdir()
    env = write(tmp_path / "envs", "deep.yaml", "name: deep\n")
    (tmp_path / "sub").mkdir()
    write(tmp_path, "root.yaml", f"environment: envs/deep.yaml\n{BLOCK}\n")
    s = load_scenario(write(tmp_path / "sub", "leaf.yaml", "base: ../root.yaml\n"))
    assert resolve_resource(s.environment, "environments", Path(s.source)) == env.resolve()


BAD_INHERITANCE = [
    ({"a.yaml": "base: b\n" + BLOCK, "b.yaml": "base: a\n"}, "a.yaml", ["a.yaml: base:", "cycle", "a -> b -> a"]),
    ({"a.yaml": "base: a\n" + BLOCK}, "a.yaml", ["a.yaml: base:", "cycle", "a -> a"]),
    ({"a.yaml": "base: no_such_diagram\n" + BLOCK}, "a.yaml", ["a.yaml: base:", "no_such_diagram", "available diagrams", "paper"]),
    ({"a.yaml": "base: [b]\n" + BLOCK}, "a.yaml", ["a.yaml: base:", "name or path"]),
    ({"a.yaml": "base: b\nduratoin: 3\n", "b.yaml": BLOCK}, "a.yaml", ["a.yaml: duratoin: unknown key", "allowed keys: base, name"]),
    ({"a.yaml": "base: b\n", "b.yaml": "duratoin: 3\n" + BLOCK}, "a.yaml", ["b.yaml: duratoin: unknown key"]),
    ({"a.yaml": "base: b\n", "b.yaml": "blocks: {c: !StandingPid {}}"}, "a.yaml", ["b.yaml: blocks.c", "!StandingPid"]),
    ({"a.yaml": "base: b\nblocks: {c: !StandingPd {kp: 1}}\n", "b.yaml": BLOCK}, "a.yaml", ["a.yaml: blocks.c.kp: unknown key"]),
    ({"a.yaml": "base: b\nblocks: {d: null}\n", "b.yaml": BLOCK}, "a.yaml", ["a.yaml: blocks.d", "no slot 'd'", "c"]),
    ({"a.yaml": "blocks: {d: null, c: !StandingPd {}}\n"}, "a.yaml", ["a.yaml: blocks.d", "names no base"]),
    ({"a.yaml": "base: b\nblocks: {c: null}\n", "b.yaml": BLOCK}, "a.yaml", ["a.yaml: blocks: no blocks"]),
    ({"a.yaml": "base: b\n", "b.yaml": "- 1\n- 2\n"}, "a.yaml", ["b.yaml: expected a mapping"]),
]


@pytest.mark.parametrize("files,top,needles", BAD_INHERITANCE, ids=[n[-1] for _, _, n in BAD_INHERITANCE])
def test_bad_inheritance_gives_one_line_naming_the_file_that_holds_the_mistake(tmp_path, files, top, needles):
    for name, text in files.items():
        write(tmp_path, name, text)
    with pytest.raises(ConfigError) as info:
        load_scenario(tmp_path / top)
    message = str(info.value)
    assert "\n" not in message
    for needle in needles:
        assert needle in message, message


def test_an_overlay_cannot_name_a_base():
    with pytest.raises(ConfigError, match="base: only a diagram file"):
        load_scenario("standing", ["base: paper"])
