"""LiquidForcesSystem: buoyancy and drag laws, ports, inputs, bad input, NaN handling."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydrake.common.yaml import yaml_load_typed
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.systems.framework import DiagramBuilder

from hydrowalk.errors import ConfigError
from hydrowalk.geometry import Box, Capsule, Shape, Sphere
from hydrowalk.liquid.liquid_forces import LiquidForces, LiquidForcesSystem
from hydrowalk.liquid.medium import Liquid, LiquidChange
from hydrowalk.liquid.rigs import FreeBodyRig, free_body_rig
from hydrowalk.registry import REGISTRY

G = 9.81


def rig_for(shapes: list[Shape], liquid: Liquid, **config) -> FreeBodyRig:
    return free_body_rig([shapes], liquid, LiquidForces(**config), connect_forces=False)


def spatial_force(rig: FreeBodyRig, body: int = 0) -> np.ndarray:
    forces = rig.liquid.GetOutputPort("applied_spatial_force").Eval(rig.liquid_context)
    for force in forces:
        if force.body_index == rig.bodies[body].index():
            assert np.allclose(force.p_BoBq_B, 0.0)
            return force.F_Bq_W.get_coeffs().copy()
    return np.zeros(6)


@pytest.mark.parametrize(
    "shape",
    [
        Sphere([0, 0, 0], 0.1),
        Box([0, 0, 0], [0.3, 0.2, 0.1], [0.3, 0.2, 0.1]),
        Capsule([-0.025, 0, -0.125], [0.025, 0.0, 0.125], 0.06),
    ],
    ids=lambda s: type(s).__name__,
)
def test_fully_immersed_buoyancy_is_rho_g_v(shape: Shape) -> None:
    rig = rig_for([shape], Liquid(height=2.0, density=1000.0))
    rig.set_state(0, RigidTransform(RollPitchYaw(0.4, -0.3, 1.0), [0.2, 0.1, 1.0]))
    expected = 1000.0 * G * shape.volume()
    assert rig.output("buoyancy_force")[2] == pytest.approx(expected, rel=1e-9)
    assert rig.output("immersed_volume")[0] == pytest.approx(shape.volume(), rel=1e-9)
    F = spatial_force(rig)
    assert F[5] == pytest.approx(expected, rel=1e-9)
    assert np.allclose(F[[3, 4]], 0.0, atol=1e-9 * expected)
    assert np.allclose(F[:3], 0.0, atol=1e-9 * expected)  # centred shapes: buoyancy acts at the origin


def test_half_immersed_sphere_gets_half_at_the_hemisphere_centroid() -> None:
    r = 0.1
    rig = rig_for([Sphere([0, 0, 0], r)], Liquid(height=0.5))
    rig.set_state(0, RigidTransform(RollPitchYaw(0.3, 0.2, 0.1), [0.0, 0.0, 0.5]))
    assert rig.output("immersed_volume")[0] == pytest.approx(0.5 * 4 / 3 * math.pi * r**3, rel=1e-12)
    assert rig.output("buoyancy_center") == pytest.approx([0.0, 0.0, 0.5 - 3 / 8 * r], abs=1e-12)


def test_offset_centre_of_buoyancy_gives_torque() -> None:
    shape = Sphere([0.1, 0.0, 0.0], 0.05)
    rig = rig_for([shape], Liquid(height=2.0))
    rig.set_state(0, RigidTransform([0, 0, 1.0]))
    F = spatial_force(rig)
    # Up-force rho g V at x = +0.1: torque about the origin is r x F = -0.1 F_z about y.
    assert F[1] == pytest.approx(-0.1 * F[5], rel=1e-12)


def test_flat_plate_facing_the_flow() -> None:
    rho, mu, cd, v = 1000.0, 2.0, 1.3, 0.7
    plate = Box([0, 0, 0], [0.01, 0.3, 0.2])
    rig = rig_for([plate], Liquid(height=2.0, density=rho, viscosity=mu), drag_coefficient=cd, buoyancy=False)
    rig.set_state(0, RigidTransform([0, 0, 1.0]), [0, 0, 0, v, 0, 0])
    expected = 0.5 * rho * v * v * (0.3 * 0.2) * cd * mu
    drag = rig.output("drag_force")
    assert drag[0] == pytest.approx(-expected, rel=1e-12)
    assert drag[1:] == pytest.approx([0, 0], abs=1e-12 * expected)
    assert rig.output("drag_power")[0] == pytest.approx(-expected * v, rel=1e-12)


def test_elements_facing_away_contribute_nothing() -> None:
    # A cube moving along +x: only the +x face meets the flow (the side faces are parallel
    # to it and the -x face looks away), so the drag is that of one face, not two.
    cube = Box([0, 0, 0], [0.2, 0.2, 0.2])
    rig = rig_for([cube], Liquid(height=2.0), buoyancy=False)
    rig.set_state(0, RigidTransform([0, 0, 1.0]), [0, 0, 0, 1.0, 0, 0])
    assert rig.output("drag_force")[0] == pytest.approx(-0.5 * 1000 * 0.04, rel=1e-12)
    # A body spinning about the axis of a sphere: every element moves tangentially: no drag.
    ball = rig_for([Sphere([0, 0, 0], 0.1)], Liquid(height=2.0), buoyancy=False)
    ball.set_state(0, RigidTransform([0, 0, 1.0]), [0, 0, 5.0, 0, 0, 0])
    assert np.abs(ball.output("drag_force")).max() < 1e-12


def test_body_above_the_surface_feels_nothing() -> None:
    rig = rig_for([Capsule([0, 0, -0.1], [0, 0, 0.1], 0.05)], Liquid(height=0.5))
    rig.set_state(0, RigidTransform(RollPitchYaw(0.5, 0.1, 0), [0, 0, 0.8]), [1, 2, 3, 1, -2, -3])
    for port in ("immersed_volume", "buoyancy_force", "drag_force", "drag_torque_about_parent", "drag_power"):
        assert np.all(rig.output(port) == 0.0), port
    assert rig.liquid.GetOutputPort("applied_spatial_force").Eval(rig.liquid_context) == []
    assert rig.output("surface_height_at_root")[0] == 0.5


def test_elements_below_the_floor_are_dry_and_buoyancy_stops_at_the_floor() -> None:
    box = Box([0, 0, 0], [0.2, 0.2, 0.2])
    rig = rig_for([box], Liquid(height=0.5))
    # Sunk 5 cm into the floor (as contact lets a sole sink): 15 cm of it is in the liquid.
    rig.set_state(0, RigidTransform([0, 0, 0.05]), [0, 0, 0, 0, 0, -1.0])
    assert rig.output("immersed_volume")[0] == pytest.approx(0.2 * 0.2 * 0.15, rel=1e-12)
    assert rig.output("buoyancy_center")[2] == pytest.approx(0.075, rel=1e-12)
    # Moving down, only the bottom face would meet the flow, and it is under the floor.
    assert np.all(rig.output("drag_force") == 0.0)


def per_element_reference(
    rig: FreeBodyRig, liquid: Liquid, body: int = 0, cd: float = 1.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Drag force, torque about the body origin and about the parent joint, and power, summed
    element by element in world coordinates (the paper's formula, with a square root)."""
    elements = rig.liquid.surface_elements(body)
    X = rig.plant.EvalBodyPoseInWorld(rig.plant_context, rig.bodies[body])
    V = rig.plant.EvalBodySpatialVelocityInWorld(rig.plant_context, rig.bodies[body])
    R, p = X.rotation().matrix(), X.translation()
    centres = p + elements.centres @ R.T
    normals = elements.normals @ R.T
    velocity = V.translational() + np.cross(V.rotational(), centres - p) - np.asarray(liquid.current)
    speed = np.linalg.norm(velocity, axis=1)
    unit = velocity / np.where(speed > 0, speed, 1.0)[:, None]
    surface = (
        np.interp(centres[:, 0], *np.array(liquid.profile).T)
        if liquid.profile
        else np.full(len(centres), liquid.height)
    )
    wet = (centres[:, 2] >= 0) & (centres[:, 2] < surface)
    area_normal = elements.areas * np.maximum(0.0, np.sum(normals * unit, axis=1)) * wet
    forces = -0.5 * liquid.density * speed[:, None] ** 2 * area_normal[:, None] * cd * liquid.viscosity * unit
    joint = p + R @ rig.liquid.parent_joint_origin(body)
    power = float(np.sum(forces * velocity))
    return (
        forces.sum(axis=0),
        np.cross(centres - p, forces).sum(axis=0),
        np.cross(centres - joint, forces).sum(axis=0),
        power,
    )


@settings(max_examples=40, deadline=None)
@given(
    rpy=st.tuples(st.floats(-3, 3), st.floats(-1.5, 1.5), st.floats(-3, 3)),
    z=st.floats(0.0, 0.6),
    velocity=st.tuples(*[st.floats(-3, 3)] * 6),
    current=st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-0.2, 0.2)),
)
def test_drag_matches_element_sum_and_never_gives_power(rpy, z, velocity, current) -> None:
    liquid = Liquid(height=0.4, density=1000.0, viscosity=1.5, current=list(current))
    rig = RANDOM_RIG.get(liquid)
    rig.set_state(0, RigidTransform(RollPitchYaw(*rpy), [0.1, -0.2, z]), list(velocity))
    force, torque, torque_parent, power = per_element_reference(rig, liquid)
    scale = 1e-9 * (1 + np.abs(force).max())
    assert rig.output("drag_force") == pytest.approx(force, abs=scale)
    assert rig.output("drag_torque_about_parent") == pytest.approx(torque_parent, abs=scale)
    assert rig.output("drag_power")[0] <= 0.0
    assert rig.output("drag_power")[0] == pytest.approx(power, abs=scale)
    total = spatial_force(rig)
    buoyancy = rig.output("buoyancy_force")
    cob = rig.output("buoyancy_center") - rig.plant.EvalBodyPoseInWorld(rig.plant_context, rig.bodies[0]).translation()
    assert total[3:] == pytest.approx(force + buoyancy, abs=scale)
    assert total[:3] == pytest.approx(torque + np.cross(cob, buoyancy), abs=scale)


class _RandomRig:
    """One rig per current (building a rig costs more than a hypothesis example)."""

    def __init__(self) -> None:
        self._rigs: dict = {}

    def get(self, liquid: Liquid) -> FreeBodyRig:
        key = tuple(liquid.current)
        if key not in self._rigs:
            shapes = [
                Capsule([0.0, 0.0, -0.12], [0.02, 0.0, 0.1], 0.05),
                Box([0.05, 0.0, 0.14], [0.12, 0.08, 0.06], [0.2, 0.0, 0.1]),
            ]
            self._rigs = {key: rig_for(shapes, liquid, buoyancy=True)}
        return self._rigs[key]


RANDOM_RIG = _RandomRig()


def test_torque_about_parent_uses_the_joint_origin() -> None:
    from pydrake.multibody.plant import MultibodyPlant

    from hydrowalk.model.character import load_character
    from hydrowalk.model.plant import add_character

    spec = load_character()
    plant = MultibodyPlant(1e-3)
    model = add_character(plant, spec)
    plant.Finalize()
    system = LiquidForcesSystem(plant, {model.bodies[b.name]: b.volume for b in spec.bodies}, Liquid(height=1.0))
    names = system.body_names
    assert system.parent_joint_origin(names.index("pelvis")) == pytest.approx([0, 0, 0])
    assert system.parent_joint_origin(names.index("l_lower_leg")) == pytest.approx(
        spec.joint("l_knee").position_in_child
    )
    assert system.parent_joint_origin(names.index("r_toes")) == pytest.approx(spec.joint("r_toe").position_in_child)


def test_forces_scale_with_density_viscosity_and_speed_squared() -> None:
    shape = Capsule([0.0, 0.0, -0.12], [0.02, 0.0, 0.1], 0.05)
    pose = RigidTransform(RollPitchYaw(0.3, 0.7, -0.2), [0.0, 0.0, 0.35])
    velocity = np.array([0.3, -0.5, 0.2, 0.4, 0.1, -0.3])

    def outputs(density: float, viscosity: float, speed_factor: float) -> tuple[np.ndarray, np.ndarray]:
        rig = rig_for([shape], Liquid(height=0.4, density=density, viscosity=viscosity))
        rig.set_state(0, pose, velocity * speed_factor)
        return rig.output("buoyancy_force"), np.concatenate(
            [rig.output("drag_force"), rig.output("drag_torque_about_parent")]
        )

    buoyancy, drag = outputs(1000.0, 1.0, 1.0)
    assert np.abs(drag).max() > 1.0
    b2, d2 = outputs(1500.0, 1.0, 1.0)
    assert b2 == pytest.approx(1.5 * buoyancy, rel=1e-12) and d2 == pytest.approx(1.5 * drag, rel=1e-12)
    b3, d3 = outputs(1000.0, 3.0, 1.0)
    assert b3 == pytest.approx(buoyancy, rel=1e-12) and d3 == pytest.approx(3.0 * drag, rel=1e-12)
    b4, d4 = outputs(1000.0, 1.0, 2.0)
    assert b4 == pytest.approx(buoyancy, rel=1e-12) and d4 == pytest.approx(4.0 * drag, rel=1e-12)


def test_profile_is_evaluated_at_each_element_and_at_the_body_for_buoyancy() -> None:
    liquid = Liquid(profile=[[0.0, 0.0], [2.0, 1.0]])
    rig = rig_for([Sphere([0, 0, 0], 0.1)], liquid)
    for x, expected_height in ((-1.0, 0.0), (1.0, 0.5), (1.5, 0.75), (3.0, 1.0)):
        rig.set_state(0, RigidTransform([x, 0, 0.5]))
        assert rig.output("surface_height_at_root")[0] == pytest.approx(expected_height, rel=1e-12)
    rig.set_state(0, RigidTransform([1.0, 0, 0.5]))
    assert rig.output("immersed_volume")[0] == pytest.approx(0.5 * 4 / 3 * math.pi * 0.1**3, rel=1e-12)


def test_schedule_changes_height_density_and_viscosity_in_time() -> None:
    liquid = Liquid(
        height=0.5,
        schedule=[
            LiquidChange(time=1.0, height=1.0),
            LiquidChange(time=2.0, density=1500.0),
            LiquidChange(time=3.0, viscosity=3.0),
        ],
    )
    rig = rig_for([Sphere([0, 0, 0], 0.1)], liquid)
    rig.set_state(0, RigidTransform([0, 0, 0.5]))
    expected = {0.5: (0.5, 1000.0, 1.0), 1.5: (1.0, 1000.0, 1.0), 2.5: (1.0, 1500.0, 1.0), 3.5: (1.0, 1500.0, 3.0)}
    for t, state in expected.items():
        rig.context.SetTime(t)
        assert rig.output("liquid_state") == pytest.approx(state)
    rig.context.SetTime(0.5)
    assert rig.output("immersed_volume")[0] == pytest.approx(0.5 * 4 / 3 * math.pi * 0.001, rel=1e-12)
    rig.context.SetTime(2.5)
    assert rig.output("buoyancy_force")[2] == pytest.approx(1500 * G * 4 / 3 * math.pi * 0.001, rel=1e-12)


def test_connected_liquid_parameters_override_and_shift_a_profile() -> None:
    liquid = Liquid(height=0.2, profile=[[0.0, 0.2], [10.0, 0.6]])
    rig = rig_for([Sphere([0, 0, 0], 0.1)], liquid)
    rig.set_state(0, RigidTransform([5.0, 0, 0.9]))
    port = rig.liquid.GetInputPort("liquid_parameters")
    port.FixValue(rig.liquid_context, [0.2, 1000.0, 1.0])
    assert rig.output("surface_height_at_root")[0] == pytest.approx(0.4)
    port.FixValue(rig.liquid_context, [0.7, 2000.0, 2.0])
    assert rig.output("surface_height_at_root")[0] == pytest.approx(0.9)
    assert rig.output("liquid_state") == pytest.approx([0.7, 2000.0, 2.0])
    assert rig.output("immersed_volume")[0] == pytest.approx(0.5 * 4 / 3 * math.pi * 0.001, rel=1e-12)
    assert rig.output("buoyancy_force")[2] == pytest.approx(2000 * G * 0.5 * 4 / 3 * math.pi * 0.001, rel=1e-12)


def test_nan_pose_gives_zero_forces_and_raises_the_flag() -> None:
    rig = rig_for([Sphere([0, 0, 0], 0.1)], Liquid(height=1.0))
    rig.set_state(0, RigidTransform([0, 0, 0.5]), [0, 0, 0, 1, 0, 0])
    assert rig.output("input_not_finite")[0] == 0.0
    # The plant refuses NaN through SetPositions; a diverged step writes it into the state.
    rig.plant_context.get_mutable_discrete_state_vector().SetAtIndex(4, math.nan)
    assert rig.output("input_not_finite")[0] == 1.0
    assert rig.liquid.GetOutputPort("applied_spatial_force").Eval(rig.liquid_context) == []
    for port in ("immersed_volume", "buoyancy_force", "drag_force", "drag_torque_about_parent", "drag_power"):
        values = rig.output(port)
        assert np.all(values == 0.0), port
    assert np.isfinite(rig.output("surface_height_at_root")).all()


@pytest.mark.parametrize(
    ("liquid", "message"),
    [
        (Liquid(height=0.5, density=-1.0), "liquid.density"),
        (Liquid(height=0.5, viscosity=-0.5), "liquid.viscosity"),
        (Liquid(height=math.nan), "liquid.height"),
        (Liquid(height=0.5, schedule=[LiquidChange(time=1.0, density=-3.0)]), "schedule[0].density"),
        (Liquid(profile=[[1.0, 0.2], [0.5, 0.3]]), "profile[1]"),
    ],
)
def test_bad_liquid_is_a_config_error(liquid: Liquid, message: str) -> None:
    with pytest.raises(ConfigError, match=message.replace("[", r"\[").replace("]", r"\]")):
        rig_for([Sphere([0, 0, 0], 0.1)], liquid)


def test_bad_config_and_missing_volume_are_config_errors() -> None:
    with pytest.raises(ConfigError, match="element_size"):
        rig_for([Sphere([0, 0, 0], 0.1)], Liquid(height=0.5), element_size=0.0)
    with pytest.raises(ConfigError, match="drag_coefficient"):
        rig_for([Sphere([0, 0, 0], 0.1)], Liquid(height=0.5), drag_coefficient=-1.0)
    with pytest.raises(ConfigError, match="'body_0' has no volume"):
        rig_for([], Liquid(height=0.5))


def test_config_loads_from_yaml_and_is_registered() -> None:
    config = yaml_load_typed(schema=LiquidForces, data="{element_size: 0.03, drag_coefficient: 1.2, drag: false}")
    assert config == LiquidForces(element_size=0.03, drag_coefficient=1.2, drag=False)
    block = REGISTRY.for_config(config)
    assert block.config_type is LiquidForces


def test_factory_builds_the_block_for_the_character() -> None:
    from pydrake.multibody.plant import AddMultibodyPlantSceneGraph

    from hydrowalk.build_context import BuildContext
    from hydrowalk.environment import Environment
    from hydrowalk.liquid.liquid_forces import make_liquid_forces
    from hydrowalk.model.character import load_character
    from hydrowalk.model.plant import add_character

    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 1e-3)
    model = add_character(plant, load_character(), scene_graph)
    plant.Finalize()
    ctx = BuildContext(
        builder,
        plant,
        scene_graph,
        model,
        Environment(liquid=Liquid(height=1.0)),
        None,
        None,
        "liquid",
        "diagrams/test.yaml",
    )
    system = make_liquid_forces(LiquidForces(element_size=0.04), ctx)
    assert system.get_name() == "liquid"
    assert system.body_names == model.body_names()
    assert system.GetOutputPort("immersed_volume").size() == len(model.body_names())
    assert system.optional_inputs == {"liquid_parameters", "body_kinematics"}  # the builder may leave them unconnected
    ctx.model.spec.bodies[0].volume = []
    with pytest.raises(ConfigError, match=r"diagrams/test.yaml: blocks.liquid: body 'pelvis' has no volume"):
        make_liquid_forces(LiquidForces(), ctx)


def test_every_output_reads_one_cached_evaluation(monkeypatch: pytest.MonkeyPatch) -> None:
    import hydrowalk.liquid.liquid_forces as module

    rig = rig_for([Sphere([0, 0, 0], 0.1)], Liquid(height=1.0))
    rig.set_state(0, RigidTransform([0, 0, 0.5]), [0, 0, 0, 1, 0, 0])
    calls = []
    kernel = module.evaluate

    def counting(*args):
        calls.append(1)
        return kernel(*args)

    monkeypatch.setattr(module, "evaluate", counting)
    names = [rig.liquid.get_output_port(i).get_name() for i in range(rig.liquid.num_output_ports())]
    assert set(names) >= {
        "applied_spatial_force",
        "immersed_volume",
        "buoyancy_force",
        "drag_force",
        "drag_torque_about_parent",
        "drag_power",
        "surface_height_at_root",
    }
    for name in names:
        rig.liquid.GetOutputPort(name).Eval(rig.liquid_context)
    assert len(calls) == 1
    rig.set_state(0, RigidTransform([0, 0, 0.55]))
    for name in names:
        rig.liquid.GetOutputPort(name).Eval(rig.liquid_context)
    assert len(calls) == 2


def test_contexts_do_not_share_results() -> None:
    rig = rig_for([Sphere([0, 0, 0], 0.1)], Liquid(height=1.0))
    rig.set_state(0, RigidTransform([0, 0, 0.5]), [0, 0, 0, 1, 0, 0])
    first = spatial_force(rig).copy()
    clone = rig.context.Clone()
    clone_liquid = rig.liquid.GetMyContextFromRoot(clone)
    port = rig.liquid.GetOutputPort("applied_spatial_force")
    assert port.Eval(clone_liquid)[0].F_Bq_W.get_coeffs() == pytest.approx(first)
    # A new state in the original context must not change what the clone reports.
    rig.set_state(0, RigidTransform([0, 0, 0.5]), [0, 0, 0, 3, 0, 0])
    assert spatial_force(rig)[3] == pytest.approx(9 * first[3])
    assert port.Eval(clone_liquid)[0].F_Bq_W.get_coeffs() == pytest.approx(first)
