"""The Bip as SDFormat: the committed files are the generator's output, Drake parses them into the
hand-built plant (up to Drake's pose and inertia round-off), and (long) a 10 s walk gives the same metrics."""

from pathlib import Path

import numpy as np
import pytest
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder

from hydrowalk.control.linear_ipm import rest_ankle_height
from hydrowalk.control.reference import ROLES, role_joint
from hydrowalk.errors import ConfigError
from hydrowalk.model.character import load_character
from hydrowalk.model.control_map import BIP_CONTROL_PATH, load_character_control
from hydrowalk.model.plant import add_character
from hydrowalk.model.sdformat import BIP_SDF_PATH, add_sdf_character, character_sdf, read_character_sdf
from tests.tools_loader import load_tool


def _plant(add):
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 5e-4)
    model = add(plant, scene_graph)
    plant.Finalize()
    return plant, scene_graph, model


@pytest.fixture(scope="module")
def pair():
    spec = load_character()
    hand = _plant(lambda plant, sg: add_character(plant, spec, sg))
    parsed = _plant(lambda plant, sg: add_sdf_character(plant, BIP_SDF_PATH, sg))
    return spec, hand, parsed


def test_committed_files_are_the_generators_output():
    tool = load_tool("bip_sdf")
    assert BIP_SDF_PATH.read_text() == tool.bip_sdf_text(), "run tools/bip_sdf.py after changing bip.yaml"
    assert BIP_CONTROL_PATH.read_text() == tool.bip_control_text(), "run tools/bip_sdf.py after changing bip.yaml"


def test_the_file_reads_back_to_the_character_file_exactly():
    spec = load_character()
    back = read_character_sdf(BIP_SDF_PATH)
    assert back.bodies == spec.bodies and back.joints == spec.joints
    assert (back.root, back.feet, back.friction) == (spec.root, spec.feet, spec.friction)


def test_parsed_plant_equals_the_hand_built_one(pair):
    spec, (p1, _, m1), (p2, _, m2) = pair
    assert (p1.num_positions(), p1.num_velocities(), p1.num_actuators()) == (p2.num_positions(), p2.num_velocities(), 0)
    for b in spec.bodies:
        a, c = m1.bodies[b.name], m2.bodies[b.name]
        assert int(a.index()) == int(c.index())
        assert a.default_mass() == c.default_mass() == b.mass
        # Drake's parser forms I/m in its own order of operations: equal within 1 ulp.
        np.testing.assert_allclose(c.default_spatial_inertia().CopyToFullMatrix6(), a.default_spatial_inertia().CopyToFullMatrix6(), rtol=3e-16, atol=0)
        np.testing.assert_allclose(c.default_rotational_inertia().get_moments(), b.inertia, rtol=3e-16, atol=0)
        assert len(m2.collision_ids[b.name]) == len(b.contact or b.volume)
    for j in spec.joints:
        a, c = m1.joints[j.name], m2.joints[j.name]
        assert a.type_name() == c.type_name()
        assert (a.position_start(), a.velocity_start(), a.num_positions()) == (c.position_start(), c.velocity_start(), c.num_positions())
        assert a.parent_body().name() == c.parent_body().name() and a.child_body().name() == c.child_body().name()
        np.testing.assert_array_equal(a.position_lower_limits(), c.position_lower_limits())
        np.testing.assert_array_equal(a.position_upper_limits(), c.position_upper_limits())
        for fa, fc in ((a.frame_on_parent(), c.frame_on_parent()), (a.frame_on_child(), c.frame_on_child())):
            # libsdformat's quaternion pose graph rounds the joint frames by a few 1e-16.
            np.testing.assert_allclose(fc.GetFixedPoseInBodyFrame().GetAsMatrix34(), fa.GetFixedPoseInBodyFrame().GetAsMatrix34(), rtol=0, atol=3e-16)
    assert m2.effort_limits(p2.num_velocities()).tolist() == m1.effort_limits(p1.num_velocities()).tolist()
    # Same world poses of every body in a non-trivial configuration.
    c1, c2 = p1.CreateDefaultContext(), p2.CreateDefaultContext()
    q = np.random.default_rng(3).uniform(-0.4, 0.4, p1.num_positions())
    q[:4] = [0.9, 0.1, -0.3, 0.2]
    p1.SetPositions(c1, q)
    p2.SetPositions(c2, q)
    for b in spec.bodies:
        X1 = p1.EvalBodyPoseInWorld(c1, m1.bodies[b.name]).GetAsMatrix34()
        X2 = p2.EvalBodyPoseInWorld(c2, m2.bodies[b.name]).GetAsMatrix34()
        np.testing.assert_allclose(X2, X1, rtol=0, atol=1e-14)
    np.testing.assert_allclose(p2.CalcMassMatrix(c2), p1.CalcMassMatrix(c1), rtol=0, atol=1e-13)


def test_parsed_geometry_and_friction(pair):
    spec, _, (p2, sg2, m2) = pair
    inspector = sg2.model_inspector()
    from pydrake.geometry import Role

    for b in spec.bodies:
        for gid, shape in zip(m2.collision_ids[b.name], b.contact or b.volume, strict=True):
            props = inspector.GetProximityProperties(gid)
            friction = props.GetProperty("material", "coulomb_friction")
            assert friction.static_friction() == friction.dynamic_friction() == spec.friction
            drake_shape = inspector.GetShape(gid)
            assert type(drake_shape).__name__ == type(shape).__name__
            if hasattr(shape, "radius"):
                assert drake_shape.radius() == shape.radius
        visuals = inspector.GetGeometries(p2.GetBodyFrameIdOrThrow(m2.bodies[b.name].index()), Role.kIllustration)
        assert len(visuals) == len(b.volume)


def test_a_mismatch_between_drake_and_the_attributes_is_a_config_error(tmp_path: Path):
    text = BIP_SDF_PATH.read_text().replace(
        '<pose relative_to="pelvis">0 0.1 -0.05', '<pose relative_to="pelvis">0 0.12 -0.05', 1
    )
    path = tmp_path / "bip.sdf"
    path.write_text(text)
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlantSceneGraph(builder, 5e-4)
    with pytest.raises(ConfigError, match="joint 'l_hip'"):
        add_sdf_character(plant, path)


def test_another_character_round_trips(tmp_path: Path):
    """Any CharacterSpec survives the generator and Drake: a narrower Bip with heavier feet."""
    spec = load_character()
    spec.name = "variant"
    spec.body("l_foot").mass = spec.body("r_foot").mass = 1.7
    spec.joint("l_knee").upper = spec.joint("r_knee").upper = [2.0]
    path = tmp_path / "variant.sdf"
    path.write_text(character_sdf(spec))
    plant, _, model = _plant(lambda p, sg: add_sdf_character(p, path, sg))
    assert plant.CalcTotalMass(plant.CreateDefaultContext()) == pytest.approx(spec.total_mass, abs=1e-12)
    assert model.joints["r_knee"].position_upper_limits()[0] == 2.0
    assert plant.GetModelInstanceName(model.instance) == "variant"


def test_controller_map_matches_the_character_and_the_controllers():
    control = load_character_control()
    spec = read_character_sdf(BIP_SDF_PATH)
    joints = {j.name: j for j in spec.joints}
    bodies = {b.name for b in spec.bodies}
    assert control.model == BIP_SDF_PATH.name and control.feet == spec.feet
    for a, b in control.mirror.items():
        assert control.mirror[b] == a and (a in joints or a in bodies)
        if a in joints:
            # Mirror joints sit at mirror-image places: y flips, x and z stay.
            pa, pb = np.asarray(joints[a].position_in_parent), np.asarray(joints[b].position_in_parent)
            np.testing.assert_array_equal(pa * [1, -1, 1], pb)
            assert joints[a].type == joints[b].type
    for role in ROLES[1:]:
        assert role_joint(role, 0) == control.roles_left_stance[role]
        assert role_joint(role, 1) == control.mirror.get(control.roles_left_stance[role], control.roles_left_stance[role])
        assert role_joint(role, 0) in joints
    left, right = control.soles["left"], control.soles["right"]
    assert np.array_equal(np.asarray(left.points) * [1, -1], np.asarray(right.points)[[1, 0, 3, 2, 5, 4]])
    model = type("M", (), {"spec": spec})()
    assert left.ankle_height == rest_ankle_height(model)


@pytest.mark.long
def test_a_10_s_walk_gives_the_hand_built_plants_metrics():
    """paper.yaml at 0.6 m/s in 0.5 m of water, 10 s: the parsed Bip against the hand-built one."""
    from hydrowalk.builder import build_diagram
    from hydrowalk.environment import load_environment
    from hydrowalk.runner import run_scenario
    from hydrowalk.scenario import load_scenario, resolve_resource

    scenario = load_scenario("diagrams/paper.yaml", ["duration: 10.0", "environment: water_0.5", "target: {sagittal_speed: 0.6}"])
    env = load_environment(resolve_resource(scenario.environment, "environments", relative_to=Path(scenario.source)))
    metrics = []
    for character in (load_character(), None):
        built = build_diagram(scenario, env, character=character)
        metrics.append(run_scenario(scenario, env, progress=False, built=built).metrics)
    hand, parsed = metrics
    assert parsed["status"] == hand["status"] == "ok"
    for key, value in hand.items():
        if key in ("wall_time", "real_time_factor"):
            continue
        if isinstance(value, float):
            # Round-off of the parse (1e-16) grows to about 1e-14 relative over the walk.
            assert parsed[key] == pytest.approx(value, rel=1e-10, abs=1e-12), key
        else:
            assert parsed[key] == value, key
