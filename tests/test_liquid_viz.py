"""Meshcat water: drawn levels follow the profile and the schedule, recordings keep them, pool drawn."""

import base64
import re
from pathlib import Path

import numpy as np
import pytest
from pydrake.geometry import Meshcat
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from hydrowalk.environment import load_environment
from hydrowalk.liquid.surface import LiquidTimeline
from hydrowalk.viz.water import add_water_visual, surface_polyline, water_meshes

ROOT = Path(__file__).resolve().parents[1]


def static_html_messages(html: str) -> bytes:
    """The (msgpack) Meshcat messages embedded in a StaticHtml export, concatenated."""
    payloads = re.findall(r"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)", html)
    return b"".join(base64.b64decode(p) for p in payloads)


@pytest.fixture(scope="module")
def meshcat() -> Meshcat:
    return Meshcat()


def test_surface_polyline_follows_the_profile_and_the_floor_clamp() -> None:
    env = load_environment(ROOT / "environments/pool_ramp.yaml")
    timeline = LiquidTimeline(env.liquid)
    xs, heights = surface_polyline(timeline, 0.0, (-2.0, 22.0))
    assert list(xs) == [-2.0, 3.0, 6.0, 14.0, 17.0, 22.0]
    assert list(heights) == [0.0, 0.0, 0.5, 0.5, 0.0, 0.0]
    # Lowered by 0.25 m: the ramps now meet the floor half-way down them.
    xs, heights = surface_polyline(timeline, -0.25, (-2.0, 22.0))
    assert 4.5 in xs and 15.5 in xs
    assert np.interp(10.0, xs, heights) == pytest.approx(0.25)
    (volume_v, volume_f), (surface_v, surface_f) = water_meshes(xs, heights, (-2.0, 2.0))
    assert surface_f.shape[1] > 0
    assert volume_f.shape[0] == 3 and volume_f.max() < volume_v.shape[1]
    assert surface_v[2].max() == pytest.approx(0.25 + 0.002)


def test_water_is_drawn_per_level_and_recorded(meshcat: Meshcat) -> None:
    env = load_environment(ROOT / "environments/schedule_height.yaml")
    builder = DiagramBuilder()
    visual = add_water_visual(builder, meshcat, env, None)
    diagram = builder.Build()
    meshcat.StartRecording()
    simulator = Simulator(diagram)
    simulator.Initialize()
    assert visual.shown_level_path == "water/level_250"
    for t, level in ((6.0, 500), (11.0, 1000), (16.0, 500)):
        simulator.AdvanceTo(t)
        assert visual.shown_level_path == f"water/level_{level}"
    meshcat.StopRecording()
    meshcat.PublishRecording()
    for level in (250, 500, 1000):
        assert meshcat.HasPath(f"/drake/water/level_{level}/volume")
        assert meshcat.HasPath(f"/drake/water/level_{level}/surface")
    messages = static_html_messages(meshcat.StaticHtml())
    assert b"/drake/water/level_1000/volume" in messages
    assert b"set_animation" in messages and b"visible" in messages
    meshcat.Delete("water")
    meshcat.DeleteRecording()


def test_pool_is_drawn_when_enabled(meshcat: Meshcat) -> None:
    env = load_environment(ROOT / "environments/pool_ramp.yaml")
    builder = DiagramBuilder()
    add_water_visual(builder, meshcat, env, None)
    Simulator(builder.Build()).Initialize()
    for part in ("floor", "wall_left", "wall_right", "wall_start", "wall_end"):
        assert meshcat.HasPath(f"/drake/water/pool/{part}")
    meshcat.Delete("water")


def test_drawing_follows_the_liquid_system(meshcat: Meshcat) -> None:
    from pydrake.multibody.plant import MultibodyPlant
    from pydrake.multibody.tree import SpatialInertia

    from hydrowalk.geometry import Sphere
    from hydrowalk.liquid.liquid_forces import LiquidForcesSystem

    env = load_environment(ROOT / "environments/water_0.5.yaml")
    builder = DiagramBuilder()
    plant = builder.AddSystem(MultibodyPlant(1e-3))
    body = plant.AddRigidBody("ball", SpatialInertia.SolidSphereWithDensity(1000.0, 0.1))
    plant.Finalize()
    liquid = builder.AddSystem(LiquidForcesSystem(plant, {body: [Sphere([0, 0, 0], 0.1)]}, env.liquid))
    builder.Connect(plant.get_body_poses_output_port(), liquid.GetInputPort("body_poses"))
    builder.Connect(plant.get_body_spatial_velocities_output_port(), liquid.GetInputPort("body_spatial_velocities"))
    visual = add_water_visual(builder, meshcat, env, liquid)
    builder.ExportInput(liquid.GetInputPort("liquid_parameters"), "liquid_parameters")
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    diagram.GetInputPort("liquid_parameters").FixValue(context, [0.8, 1000.0, 1.0])
    simulator = Simulator(diagram, context)
    simulator.Initialize()
    assert visual.shown_level_path == "water/level_800"
    diagram.GetInputPort("liquid_parameters").FixValue(context, [0.3, 1000.0, 1.0])
    simulator.AdvanceTo(0.1)
    assert visual.shown_level_path == "water/level_300"
    meshcat.Delete("water")
