"""!LiveControls alone, with a real Meshcat: its outputs are the sliders' values (target speeds
ramped at max_speed_rate from the moment a slider moves), the liquid's, and the button clicks."""

import msgpack
import numpy as np
import pytest
from pydrake.geometry import Meshcat

from hydrowalk.environment import Environment
from hydrowalk.liquid.medium import Liquid
from hydrowalk.live.controls import CORONAL, DENSITY, SAGITTAL, THROW, VISCOSITY, WATER_HEIGHT, LiveControls
from hydrowalk.scenario import Scenario, Target
from tests.blocks.harness import REFERENCE, build_alone


@pytest.fixture(scope="module")
def meshcat():
    return Meshcat()


def test_outputs_follow_the_sliders_and_buttons(meshcat):
    scenario = Scenario(controllers=[str(REFERENCE)], target=Target(sagittal_speed=0.6, step_width=0.12))
    env = Environment(name="test", liquid=Liquid(height=0.5, density=1000.0, viscosity=1.0))
    alone = build_alone(LiveControls(max_speed_rate=0.5, ball_speed=6.0), env=env, scenario=scenario, meshcat=meshcat)
    system = alone.system
    ctx = alone.context()
    system.ExecuteInitializationEvents(ctx)
    # The start values: the diagram's first target and its liquid at t = 0.
    np.testing.assert_allclose(alone.eval(ctx, "target"), [0.6, 0.0, 0.12])
    np.testing.assert_allclose(alone.eval(ctx, "liquid_parameters"), [0.5, 1000.0, 1.0])
    np.testing.assert_allclose(alone.eval(ctx, "ball_throws"), [0, 0, 0, 0, 6.0])
    meshcat.SetSliderValue(SAGITTAL, 1.0)
    meshcat.SetSliderValue(CORONAL, -0.1)
    meshcat.SetSliderValue(WATER_HEIGHT, 0.8)
    meshcat.SetSliderValue(DENSITY, 1500.0)
    meshcat.SetSliderValue(VISCOSITY, 3.0)
    ctx.SetTime(2.0)
    alone.latch(ctx)
    np.testing.assert_allclose(alone.eval(ctx, "liquid_parameters"), [0.8, 1500.0, 3.0])
    np.testing.assert_allclose(alone.eval(ctx, "target"), [0.6, 0.0, 0.12], atol=1e-12)  # the ramp starts now
    ctx.SetTime(2.4)  # 0.4 s at 0.5 m/s^2: 0.2 m/s of the way, the coronal 0.1 reached
    np.testing.assert_allclose(alone.eval(ctx, "target"), [0.8, -0.1, 0.12], atol=1e-12)
    ctx.SetTime(5.0)
    np.testing.assert_allclose(alone.eval(ctx, "target"), [1.0, -0.1, 0.12], atol=1e-12)
    # Button clicks since the start, per direction (front, back, left, right), as the page sends them.
    for name in (THROW["left"], THROW["left"], THROW["back"]):
        meshcat._InjectWebsocketMessage(msgpack.packb({"type": "button", "name": name}))
    alone.latch(ctx)
    np.testing.assert_allclose(alone.eval(ctx, "ball_throws"), [0, 1, 2, 0, 6.0])
