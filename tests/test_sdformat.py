"""The Bip as SDFormat: the committed files are the generator's output, Drake parses them into the
hand-built plant bit for bit (also for random joint frames), and walks give identical metrics."""

from pathlib import Path

import numpy as np
import pytest
from pydrake.geometry import Role
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder

from hydrowalk.control.linear_ipm import rest_ankle_height
from hydrowalk.control.reference import ROLES, role_joint
from hydrowalk.errors import ConfigError
from hydrowalk.model.character import load_character
from hydrowalk.model.control_map import BIP_CONTROL_PATH, load_character_control
from hydrowalk.model.plant import add_character, frame_rotation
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


def _numbers(plant, scene_graph, model) -> dict[str, np.ndarray]:
    """Every number of the character in a finalized plant that the dynamics, contact or drawing use."""
    out: dict[str, np.ndarray] = {}
    for name, body in model.bodies.items():
        out[f"{name} index"] = np.array([int(body.index())])
        out[f"{name} M"] = body.default_spatial_inertia().CopyToFullMatrix6()
    for name, joint in model.joints.items():
        for side, frame in (("F", joint.frame_on_parent()), ("M", joint.frame_on_child())):
            out[f"{name} X_{side}"] = frame.GetFixedPoseInBodyFrame().GetAsMatrix34()
            out[f"{name} X_{side} is body frame"] = np.array([frame.index() == frame.body().body_frame().index()])
        out[f"{name} dofs"] = np.array([joint.position_start(), joint.velocity_start(), joint.num_positions()])
        out[f"{name} bodies"] = np.array([int(joint.parent_body().index()), int(joint.child_body().index())])
        for limit in ("position", "velocity", "acceleration"):
            out[f"{name} {limit} limits"] = np.r_[getattr(joint, f"{limit}_lower_limits")(), getattr(joint, f"{limit}_upper_limits")()]
        out[f"{name} damping"] = joint.default_damping_vector()
        if joint.type_name() == "revolute":
            out[f"{name} axis"] = joint.revolute_axis()
    inspector = scene_graph.model_inspector()
    for name, body in model.bodies.items():
        frame = plant.GetBodyFrameIdOrThrow(body.index())
        for role in (Role.kProximity, Role.kIllustration, Role.kPerception):
            for gid in inspector.GetGeometries(frame, role):
                key = f"{inspector.GetName(gid)} {role}"
                out[f"{key} pose"] = inspector.GetPoseInFrame(gid).GetAsMatrix34()
                shape = inspector.GetShape(gid)
                out[f"{key} shape"] = np.array(
                    [getattr(shape, g)() for g in ("radius", "length", "width", "depth", "height", "a", "b", "c") if hasattr(shape, g)]
                )
                if role == Role.kProximity:
                    friction = inspector.GetProximityProperties(gid).GetProperty("material", "coulomb_friction")
                    out[f"{key} friction"] = np.array([friction.static_friction(), friction.dynamic_friction()])
                    out[f"{key} order"] = np.array([model.collision_ids[name].index(gid)])
                elif role == Role.kIllustration:
                    out[f"{key} diffuse"] = inspector.GetIllustrationProperties(gid).GetProperty("phong", "diffuse").rgba
    out["default q"] = plant.GetPositions(plant.CreateDefaultContext())
    return out


def _assert_bit_identical(hand, parsed):
    a, b = _numbers(*hand), _numbers(*parsed)
    assert a.keys() == b.keys()
    differ = [k for k in a if a[k].shape != b[k].shape or not np.array_equal(a[k], b[k])]
    assert not differ, f"{len(differ)} differ, e.g. {differ[:3]}: {[(a[k], b[k]) for k in differ[:1]]}"


def test_parsed_plant_equals_the_hand_built_one_bit_for_bit(pair):
    """Masses, inertias, joint frames and axes, limits, geometry poses, shapes, friction and colours."""
    spec, (p1, s1, m1), (p2, s2, m2) = pair
    assert (p1.num_positions(), p1.num_velocities(), p1.num_actuators()) == (p2.num_positions(), p2.num_velocities(), 0)
    for j in spec.joints:
        assert m1.joints[j.name].type_name() == m2.joints[j.name].type_name()
        np.testing.assert_array_equal(m1.joint_frames[j.name].matrix(), m2.joint_frames[j.name].matrix())
    _assert_bit_identical((p1, s1, m1), (p2, s2, m2))
    assert m2.effort_limits(p2.num_velocities()).tolist() == m1.effort_limits(p1.num_velocities()).tolist()
    # The rounding is real: the frames differ from the character file's exact axes by a few 1e-16.
    exact = RigidTransform(frame_rotation(spec.joint("l_hip")), np.asarray(spec.joint("l_hip").position_in_parent, float))
    X_PF = m2.joints["l_hip"].frame_on_parent().GetFixedPoseInBodyFrame()
    assert not X_PF.IsExactlyEqualTo(exact) and X_PF.IsNearlyEqualTo(exact, 1e-15)
    # Same world poses and mass matrix in a non-trivial configuration.
    c1, c2 = p1.CreateDefaultContext(), p2.CreateDefaultContext()
    q = np.random.default_rng(3).uniform(-0.4, 0.4, p1.num_positions())
    q[:4] = [0.9, 0.1, -0.3, 0.2]
    p1.SetPositions(c1, q)
    p2.SetPositions(c2, q)
    for b in spec.bodies:
        X1 = p1.EvalBodyPoseInWorld(c1, m1.bodies[b.name]).GetAsMatrix34()
        X2 = p2.EvalBodyPoseInWorld(c2, m2.bodies[b.name]).GetAsMatrix34()
        np.testing.assert_array_equal(X2, X1)
    np.testing.assert_array_equal(p2.CalcMassMatrix(c2), p1.CalcMassMatrix(c1))


def _random_frames(spec, rng):
    """``spec`` with random joint frames, revolute axes, joint positions, shape orientations and inertias."""

    def rotation():
        Q, R = np.linalg.qr(rng.normal(size=(3, 3)))
        Q = Q * np.sign(np.diag(R))
        return Q if np.linalg.det(Q) > 0 else -Q

    for j in spec.joints:
        R = rotation()
        if j.type == "ball":
            j.frame_axes = R.T.tolist()
        elif j.type == "universal":
            j.axes = R.T[:2].tolist()
        else:
            axis = rng.normal(size=3)
            j.axis = (axis / np.linalg.norm(axis)).tolist()
        j.position_in_parent = (np.asarray(j.position_in_parent) + rng.uniform(-0.03, 0.03, 3)).tolist()
        j.position_in_child = (np.asarray(j.position_in_child) + rng.uniform(-0.03, 0.03, 3)).tolist()
    for b in spec.bodies:
        b.mass *= rng.uniform(0.5, 2.0)
        b.inertia = (np.mean(b.inertia) * rng.uniform(0.7, 1.3, 3)).tolist()  # within the triangle inequality
        for shape in b.volume + b.contact:
            if hasattr(shape, "a"):
                shape.b = (np.asarray(shape.b) + rng.uniform(-0.05, 0.05, 3)).tolist()
            if hasattr(shape, "rpy"):
                shape.rpy = rng.uniform(-1.0, 1.0, 3).tolist()
    return spec


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_any_joint_frames_give_bit_identical_plants(tmp_path: Path, seed: int):
    """The replay of the parser's arithmetic holds for any frames, not only the Bip's axis permutations."""
    spec = _random_frames(load_character(), np.random.default_rng(seed))
    path = tmp_path / "random.sdf"
    path.write_text(character_sdf(spec))
    hand = _plant(lambda plant, sg: add_character(plant, spec, sg))
    parsed = _plant(lambda plant, sg: add_sdf_character(plant, path, sg))
    _assert_bit_identical(hand, parsed)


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


def _walk_metrics(duration: float) -> tuple[dict, dict]:
    """paper.yaml at 0.6 m/s in 0.5 m of water: metrics with the hand-built Bip, then with the parsed file."""
    from hydrowalk.builder import build_diagram
    from hydrowalk.environment import load_environment
    from hydrowalk.runner import run_scenario
    from hydrowalk.scenario import load_scenario, resolve_resource

    scenario = load_scenario("diagrams/paper.yaml", [f"duration: {duration}", "environment: water_0.5", "target: {sagittal_speed: 0.6}"])
    env = load_environment(resolve_resource(scenario.environment, "environments", relative_to=Path(scenario.source)))
    metrics = []
    for character in (load_character(), None):
        built = build_diagram(scenario, env, character=character)
        metrics.append(run_scenario(scenario, env, progress=False, built=built).metrics)
    return metrics[0], metrics[1]


def _assert_same_metrics(hand: dict, parsed: dict) -> None:
    assert parsed["status"] == hand["status"] == "ok"
    timing = {"wall_time", "real_time_factor"}
    assert {k: v for k, v in parsed.items() if k not in timing} == {k: v for k, v in hand.items() if k not in timing}


def test_a_2_s_walk_gives_the_hand_built_plants_metrics_exactly():
    _assert_same_metrics(*_walk_metrics(2.0))


@pytest.mark.long
def test_a_10_s_walk_gives_the_hand_built_plants_metrics_exactly():
    _assert_same_metrics(*_walk_metrics(10.0))
