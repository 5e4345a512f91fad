"""The shipped variants inherit from paper.yaml (or coros2010.yaml) and list only what differs.

Each variant's resolved Scenario is checked against its base's resolved Scenario with the
variant file's own keys applied by hand (``dataclasses.replace`` field by field, not the loader's
YAML merge), so a loader that merged wrongly, dropped a key or leaked one from the base fails.
"""

import copy
import dataclasses
import re
import typing
from pathlib import Path

import pytest

from hydrowalk.registry import REGISTRY
from hydrowalk.scenario import NOT_INHERITED, Scenario, config_values, load_scenario, scenario_to_yaml
from hydrowalk.yaml_io import Tagged, read_yaml_file

ROOT = Path(__file__).resolve().parents[1]
DIAGRAMS = ROOT / "diagrams"
VARIANTS = {
    "demo": "paper",
    "paper_ramp": "paper",
    "paper_schedule": "paper",
    "paper_liquid": "paper",
    "paper_start": "paper",
    "paper_optimize": "paper",
    "coros2010": "paper",
    "coros2010_schedule": "coros2010",
    "coros2010_simbicon": "coros2010",
    "coros2010_start": "coros2010",
}


def _apply(value: typing.Any, override: typing.Any, hint: typing.Any) -> typing.Any:
    """``value`` (a loaded dataclass, list or scalar) with the raw YAML ``override`` applied."""
    if dataclasses.is_dataclass(value) and isinstance(override, dict):
        hints = typing.get_type_hints(type(value))
        return dataclasses.replace(value, **{k: _apply(getattr(value, k), v, hints[k]) for k, v in override.items()})
    if hasattr(type(value), "__fields__") and isinstance(override, dict):  # a Drake config struct
        value = copy.deepcopy(value)
        hints = {f.name: f.type for f in type(value).__fields__}
        for k, v in override.items():
            setattr(value, k, _apply(getattr(value, k), v, hints[k]))
        return value
    if typing.get_origin(hint) is list:
        (item,) = typing.get_args(hint)
        if dataclasses.is_dataclass(item):
            return [item(**entry) for entry in override]
        return [float(x) if item is float else x for x in override]
    if hint is float:
        return float(override)
    return override


def _expected(variant: str, base: Scenario) -> tuple[Scenario, dict]:
    raw = read_yaml_file(DIAGRAMS / f"{variant}.yaml")
    assert raw.pop("base") == VARIANTS[variant]
    blocks = dict(base.blocks)
    for slot, node in (raw.pop("blocks", None) or {}).items():
        if node is None:
            del blocks[slot]
        elif slot in blocks and type(blocks[slot]).__name__ == node.tag:
            blocks[slot] = dataclasses.replace(blocks[slot], **node.value)
        else:
            blocks[slot] = REGISTRY.get(node.tag).config_type(**node.value)
    hints = typing.get_type_hints(Scenario)
    fields = {f.name: getattr(base, f.name) for f in dataclasses.fields(Scenario) if f.name != "blocks"}
    for key in NOT_INHERITED:
        fields[key] = ""
    for key, value in raw.items():
        fields[key] = _apply(fields[key], value, hints[key])
    return Scenario(**fields, blocks=blocks), raw


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_variant_is_its_base_with_only_the_named_overrides(variant):
    base = load_scenario(VARIANTS[variant])
    loaded = load_scenario(variant)
    expected, raw = _expected(variant, base)
    for f in dataclasses.fields(Scenario):
        assert config_values(getattr(loaded, f.name)) == config_values(getattr(expected, f.name)), f"{variant}.yaml: {f.name}"
    assert list(loaded.blocks) == [s for s in base.blocks if s in expected.blocks] + [s for s in expected.blocks if s not in base.blocks]
    assert raw["name"] == variant  # each variant names itself: names are not inherited
    # The variant restates nothing its base already says: every override changes something.
    for slot, node in (read_yaml_file(DIAGRAMS / f"{variant}.yaml").get("blocks") or {}).items():
        if node is not None and slot in base.blocks and type(base.blocks[slot]).__name__ == node.tag:
            assert base.blocks[slot] != loaded.blocks[slot], f"{variant}.yaml: blocks.{slot} repeats its base's block"


def _block_entries(path: Path) -> set[str]:
    """The block lines of a diagram file, comments and spacing stripped."""
    entries, inside = set(), False
    for line in path.read_text().splitlines():
        text = line.split("#", 1)[0].rstrip()
        if not text:
            continue
        if not text.startswith(" "):
            inside = text.startswith("blocks:")
            continue
        if inside:
            entries.add(" ".join(text.split()))
    return entries


def test_no_block_line_of_paper_yaml_is_copied_into_another_diagram():
    paper = _block_entries(DIAGRAMS / "paper.yaml")
    assert len(paper) == 12
    for path in sorted(DIAGRAMS.glob("*.yaml")):
        if path.stem == "paper":
            continue
        copied = paper & _block_entries(path)
        if path.stem == "stand_in_water":
            # a standing controller with the liquid block at its defaults: not a copy of the paper's controller
            copied -= {"liquid: !LiquidForces {}"}
        assert not copied, f"{path.name} copies paper.yaml's block lines {sorted(copied)}: name 'base: paper' and list only what differs"


def test_every_walking_diagram_inherits_the_paper_controller():
    for path in sorted(DIAGRAMS.glob("*.yaml")):
        chain, name = [], path.stem
        while name:
            chain.append(name)
            name = read_yaml_file(DIAGRAMS / f"{name}.yaml").get("base")
        if "gait_phase" in load_scenario(path).blocks:
            assert chain[-1] == "paper", f"{path.name}: inherits {' -> '.join(chain)}, not paper.yaml"


def test_coros2010_is_paper_yaml_with_four_blocks_swapped():
    paper, coros = load_scenario("paper"), load_scenario("coros2010")
    assert list(paper.blocks) == list(coros.blocks)
    swapped = {slot for slot in paper.blocks if type(paper.blocks[slot]) is not type(coros.blocks[slot])}
    assert swapped == {"combiner", "foot_placement", "compensator", "velocity_controller"}
    # paper.yaml weakens the stance knee where buoyancy carries over 15 % of the weight
    # (docs/PAPER.md#stance-knee-gain-scaled-by-the-weight-on-the-legs) and adds three PD
    # extensions (docs/ROBUSTNESS.md#causes); coros2010.yaml, measured on dry ground, keeps the
    # paper's PD: each of those fields at the block's default, the rest as in paper.yaml.
    default = REGISTRY.get("PdTracking").config_type()
    extensions = (
        "stance_knee_weight_exponent",
        "stance_knee_full_weight_share",
        "yaw_excess_to_swing_hip",
        "stance_foot_yaw_damping",
        "stance_knee_rise_damping",
    )
    assert all(getattr(paper.blocks["pd"], f) != getattr(default, f) for f in extensions)
    assert coros.blocks["pd"] == dataclasses.replace(
        paper.blocks["pd"], **{f: getattr(default, f) for f in extensions}
    )
    # Two start settings differ: paper.yaml starts moving at its target speed, which holds its
    # start in deep water, and walks in at 0.6 m/s before it moves to a run's own speeds
    # (docs/ROBUSTNESS.md), while coros2010.yaml keeps the direct 0.7 m/s start its dry results
    # were measured with (docs/PAPER.md#start-at-the-target-speed).
    assert paper.start.at_target_speed and not coros.start.at_target_speed
    assert paper.start.approach_speed is not None and coros.start.approach_speed is None
    assert dataclasses.replace(paper.start, at_target_speed=False, approach_speed=None) == coros.start


@pytest.mark.parametrize("name", sorted(p.stem for p in DIAGRAMS.glob("*.yaml")))
def test_the_resolved_listing_loads_back_to_the_same_scenario(tmp_path, name):
    # `hydrowalk blocks NAME` prints the resolved diagram; as a file without a base it is the same scenario.
    scenario = load_scenario(name)
    text = scenario_to_yaml(scenario)
    assert not re.search(r"^base:", text, re.MULTILINE)  # no base key (a block may have a field named *_base)
    path = tmp_path / f"{name}.yaml"
    path.write_text(text.replace("- bip_walk_simbicon", f"- {ROOT / 'controllers' / 'bip_walk_simbicon.yaml'}"))
    again = load_scenario(path)
    assert again.blocks == scenario.blocks
    assert (again.target, again.start, again.fall, again.duration, again.name) == (
        scenario.target,
        scenario.start,
        scenario.fall,
        scenario.duration,
        scenario.name,
    )
    # Drake's config structs have no ==: compare their values.
    for key in ("plant", "simulator", "visualization"):
        assert config_values(getattr(again, key)) == config_values(getattr(scenario, key)), key
    assert list(read_yaml_file(path)["blocks"]) == list(scenario.blocks)
    assert all(isinstance(node, Tagged) for node in read_yaml_file(path)["blocks"].values())
