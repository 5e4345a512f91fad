"""Invariants of the Bip model: mass, DOFs, limits, symmetry, contact, singularity margin."""

import math

import numpy as np
import pytest
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder

from hydrowalk.model.character import load_character
from hydrowalk.model.plant import add_character, add_ground, exclude_self_collisions
from hydrowalk.model.poses import lowest_contact_height, set_start_state
from tests.tools_loader import load_tool


@pytest.fixture(scope="module")
def bip():
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 5e-4)
    model = add_character(plant, load_character(), scene_graph)
    ground = add_ground(plant, 0.8)
    plant.Finalize()
    exclude_self_collisions(scene_graph, model)
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    return plant, scene_graph, model, ground, diagram, context


def test_total_mass_and_dofs(bip):
    plant, _, model, *_ = bip
    assert plant.CalcTotalMass(plant.CreateDefaultContext()) == pytest.approx(70.4, abs=1e-9)
    assert model.spec.num_joint_dofs == 28
    # Floating base (quaternion + position: 7 q, 6 v) plus 28 joint DOFs.
    assert plant.num_positions() == 7 + 28
    assert plant.num_velocities() == 6 + 28
    assert len(model.spec.bodies) == 15


def test_effort_limits_follow_the_paper(bip):
    plant, _, model, *_ = bip
    limits = model.effort_limits(plant.num_velocities())
    assert np.all(limits[:6] == 0.0), "the floating base is unactuated"
    for spec in model.spec.joints:
        expected = 200.0 if spec.name.endswith(("hip", "knee")) else 100.0
        assert np.all(limits[model.velocity_slice(spec.name)] == expected), spec.name


def test_hinge_limits_are_in_the_plant(bip):
    _, _, model, *_ = bip
    knee = model.joints["l_knee"]
    assert knee.position_lower_limits()[0] == 0.0 and knee.position_upper_limits()[0] == 2.5
    toe = model.joints["r_toe"]
    assert toe.position_lower_limits()[0] == pytest.approx(-0.52)


def test_left_right_mirror_symmetry(bip):
    _, _, model, *_ = bip
    pos = model.spec.zero_pose_body_positions()
    for name, p in pos.items():
        if name.startswith("l_"):
            q = pos["r_" + name[2:]]
            assert np.allclose(p * [1, -1, 1], q), name
            assert model.spec.body(name).mass == model.spec.body("r_" + name[2:]).mass


def test_zero_pose_matches_cartwheel_standing_height(bip):
    # Cartwheel places the root at y = 1.035 with the feet on the ground: our
    # lowest sole point with the pelvis at that height must sit within 5 mm of z = 0.
    plant, _, model, *_ = bip
    ctx = plant.CreateDefaultContext()
    q = plant.GetPositions(ctx)
    q[4:7] = [0.0, 0.0, 1.035]
    plant.SetPositions(ctx, q)
    assert abs(lowest_contact_height(plant, ctx, model)) < 0.005


def test_ball_joint_pitch_limits_keep_clear_of_the_singularity(bip):
    _, _, model, *_ = bip
    for spec in model.spec.joints:
        if spec.type == "ball":
            assert max(abs(spec.lower[1]), abs(spec.upper[1])) <= 1.2 < math.pi / 2, spec.name


def test_ball_joint_frames_put_pitch_on_the_quiet_axis(bip):
    # Spine: pitch is the twist about the vertical; walking flexes about y.
    _, _, model, *_ = bip
    for name in ("pelvis_torso", "torso_head"):
        assert model.spec.joint(name).frame_axes[1] == [0.0, 0.0, 1.0], name
    # Hips: pitch is the sideways spread, roll the flexion, yaw the twist about the vertical
    # (a stance foot can spin on the floor by more than pi/2, a leg cannot spread that far).
    for name in ("l_hip", "r_hip"):
        axes = model.spec.joint(name).frame_axes
        assert axes[0] == [0.0, 1.0, 0.0] and abs(axes[1][0]) == 1.0 and axes[1][1:] == [0.0, 0.0], name
        assert list(np.cross(axes[0], axes[1])) == [0.0, 0.0, 1.0], name


def test_hip_twist_is_its_yaw_coordinate_and_never_singular(bip):
    # A stance foot spun 1.5 rad about the vertical under the pelvis: the hip's coordinates
    # are (0, 0, 1.5), pitch stays 0, far from the singularity; a plain flexion is the roll.
    plant, _, model, _, _, context = bip
    pc = plant.GetMyMutableContextFromRoot(context)
    for twist, flexion in ((1.5, 0.0), (-1.5, 0.0), (0.0, -0.6)):
        q = plant.GetPositions(pc).copy()
        q[model.position_slice("l_hip")] = [flexion, 0.0, twist]
        plant.SetPositions(pc, q)
        R_PT = plant.CalcRelativeTransform(pc, model.bodies["pelvis"].body_frame(), model.bodies["l_upper_leg"].body_frame()).rotation().matrix()
        expected = np.array([[math.cos(twist), -math.sin(twist), 0.0], [math.sin(twist), math.cos(twist), 0.0], [0.0, 0.0, 1.0]]) @ np.array(
            [[math.cos(flexion), 0.0, math.sin(flexion)], [0.0, 1.0, 0.0], [-math.sin(flexion), 0.0, math.cos(flexion)]]
        )
        np.testing.assert_allclose(R_PT, expected, atol=1e-12)


def test_no_self_collisions_but_ground_contact(bip):
    _, scene_graph, model, ground, *_ = bip
    inspector = scene_graph.model_inspector()
    ids = [g for gs in model.collision_ids.values() for g in gs]
    assert len(ids) > 20
    for a in ids[:8]:
        for b in ids[-8:]:
            if a != b:
                assert inspector.CollisionFiltered(a, b)
        assert not inspector.CollisionFiltered(a, ground)


def test_feet_have_spread_contact_points(bip):
    _, _, model, *_ = bip
    for foot in ("l_foot", "r_foot"):
        centers = np.array([s.center for s in model.spec.body(foot).contact])
        assert len(centers) >= 4
        assert np.ptp(centers[:, 0]) >= 0.1 and np.ptp(centers[:, 1]) >= 0.06, "grip against yaw needs spread"


def test_standing_start_pose_rests_flat_with_toe_clearance(bip):
    plant, _, model, *_ = bip
    ctx = plant.CreateDefaultContext()
    set_start_state(plant, ctx, model, "standing")
    assert abs(lowest_contact_height(plant, ctx, model)) < 1e-9
    com = plant.CalcCenterOfMassPositionInWorld(ctx)
    assert abs(com[0]) < 1e-9 and abs(com[1]) < 1e-9
    # Feet flat: every foot contact sphere touches the floor within 1 mm.
    for foot in ("l_foot", "r_foot"):
        X = plant.EvalBodyPoseInWorld(ctx, model.bodies[foot])
        bottoms = [(X @ np.asarray(s.center))[2] - s.radius for s in model.spec.body(foot).contact]
        assert max(bottoms) < 1e-3


def test_mid_stride_start_with_the_stance_foot_at_rest(bip):
    # The left foot (and its toes) still, the pelvis translating forward without turning, the
    # centre of mass at the asked speed; the default start moves every body at that speed.
    plant, _, model, *_ = bip
    ctx = plant.CreateDefaultContext()
    set_start_state(plant, ctx, model, "walking", 0.0, 0.6, 0.005, 3, stance_foot_at_rest=True)
    for name in ("l_foot", "l_toes"):
        V = plant.EvalBodySpatialVelocityInWorld(ctx, model.bodies[name])
        np.testing.assert_allclose(V.get_coeffs(), 0.0, atol=1e-9)
    V_pelvis = plant.EvalBodySpatialVelocityInWorld(ctx, model.root)
    np.testing.assert_allclose(V_pelvis.rotational(), 0.0, atol=1e-12)
    assert V_pelvis.translational()[0] > 0.6 and abs(V_pelvis.translational()[1]) < 1e-12
    com_v = plant.CalcCenterOfMassTranslationalVelocityInWorld(ctx, [model.instance])
    assert com_v[0] == pytest.approx(0.6, abs=1e-9)
    # The swing leg moves with the pelvis.
    V_swing = plant.EvalBodySpatialVelocityInWorld(ctx, model.bodies["r_foot"])
    np.testing.assert_allclose(V_swing.get_coeffs(), V_pelvis.get_coeffs(), atol=1e-9)
    set_start_state(plant, ctx, model, "walking", 0.0, 0.6, 0.005, 3)
    for name in ("l_foot", "pelvis", "r_foot"):
        np.testing.assert_allclose(plant.EvalBodySpatialVelocityInWorld(ctx, model.bodies[name]).translational(), [0.6, 0, 0], atol=1e-12)


def test_committed_model_matches_the_converter(tmp_path):
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    source = root / "third_party" / "cartwheel-3d" / "bip_character.yaml"
    conv = load_tool("convert_cartwheel")
    out = tmp_path / "bip.yaml"
    assert conv.main(["convert", str(source), str(out)]) == 0
    assert out.read_text() == (root / "hydrowalk" / "model" / "bip.yaml").read_text()
