"""The shipped environments: all load, say what they are, and hold what their names promise."""

from pathlib import Path

import pytest

from hydrowalk.environment import load_environment
from hydrowalk.liquid.surface import LiquidTimeline

ROOT = Path(__file__).resolve().parents[1]
REQUIRED = [
    "dry",
    "water_0.25",
    "water_0.5",
    "water_0.75",
    "water_1.0",
    "pool_ramp",
    "schedule_height",
    "schedule_liquid",
    "water_0.5_dense",
    "water_0.5_viscous",
]


@pytest.mark.parametrize("path", sorted((ROOT / "environments").glob("*.yaml")), ids=lambda p: p.stem)
def test_environment_loads_with_name_and_one_line_description(path: Path) -> None:
    env = load_environment(path)
    assert env.name == path.stem
    assert env.description and "\n" not in env.description.strip()


def test_required_environments_exist() -> None:
    assert {p.stem for p in (ROOT / "environments").glob("*.yaml")} >= set(REQUIRED)


def test_depths_and_presets() -> None:
    for name, height in (
        ("dry", 0.0),
        ("water_0.25", 0.25),
        ("water_0.5", 0.5),
        ("water_0.75", 0.75),
        ("water_1.0", 1.0),
    ):
        assert load_environment(ROOT / f"environments/{name}.yaml").liquid.height == height
    assert load_environment(ROOT / "environments/water_0.5_dense.yaml").liquid.density == 1500.0
    assert load_environment(ROOT / "environments/water_0.5_viscous.yaml").liquid.viscosity == 3.0


def test_pool_ramp_goes_dry_deep_dry_inside_walls() -> None:
    env = load_environment(ROOT / "environments/pool_ramp.yaml")
    surface = LiquidTimeline(env.liquid).surface
    assert env.pool.enabled
    assert env.pool.x_range[0] < 0.0 and env.pool.x_range[1] > 17.0
    assert [
        float(surface(x, env.liquid.height)) for x in (0.0, 3.0, 4.5, 6.0, 10.0, 14.0, 15.5, 17.0, 20.0)
    ] == pytest.approx([0.0, 0.0, 0.25, 0.5, 0.5, 0.5, 0.25, 0.0, 0.0])


def test_schedules_change_mid_run() -> None:
    heights = LiquidTimeline(load_environment(ROOT / "environments/schedule_height.yaml").liquid)
    assert len(set(heights.heights_ever())) >= 3
    liquid = LiquidTimeline(load_environment(ROOT / "environments/schedule_liquid.yaml").liquid)
    start = liquid.state_at(0.0)
    assert start == (0.5, 1000.0, 1.0)
    assert liquid.state_at(7.0) == (0.5, 1500.0, 1.0)
    assert liquid.state_at(12.0) == (0.5, 1500.0, 3.0)
