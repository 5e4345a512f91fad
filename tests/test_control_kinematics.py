"""Plumbing of the walking controller: torque mapping, joint coordinates, axis conversion, start pose."""

from pathlib import Path

import numpy as np
import pytest
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable

from hydrowalk.model.character import load_character
from hydrowalk.model.plant import add_character
from tests.tools_loader import load_tool

ROOT = Path(__file__).resolve().parents[1]


def random_pose(plant, sk, seed=1):
    rng = np.random.default_rng(seed)
    ctx = plant.CreateDefaultContext()
    q = plant.GetPositions(ctx).copy()
    q[7:] = rng.uniform(-0.5, 0.5, sk.n_dofs)
    quat = rng.normal(size=4)
    q[:4] = quat / np.linalg.norm(quat)
    q[4:7] = rng.normal(size=3)
    plant.SetPositions(ctx, q)
    return ctx, q


def body_arrays(plant, ctx, model, sk):
    R = np.array([plant.EvalBodyPoseInWorld(ctx, model.bodies[n]).rotation().matrix() for n in sk.body_names])
    p = np.array([plant.EvalBodyPoseInWorld(ctx, model.bodies[n]).translation() for n in sk.body_names])
    return R, p


def test_torque_to_generalized_force_matches_the_plant_jacobians_for_every_joint(bip):
    plant, model, sk = bip
    for seed in (1, 2):
        ctx, _ = random_pose(plant, sk, seed)
        R, _ = body_arrays(plant, ctx, model, sk)
        tau = np.random.default_rng(seed).normal(size=(sk.n_joints, 3))
        W = plant.world_frame()
        expected = np.zeros(plant.num_velocities())
        for j in range(sk.n_joints):
            child = model.bodies[sk.body_names[sk.child[j]]].body_frame()
            parent = model.bodies[sk.body_names[sk.parent[j]]].body_frame()
            Jc = plant.CalcJacobianAngularVelocity(ctx, JacobianWrtVariable.kV, child, W, W)
            Jp = plant.CalcJacobianAngularVelocity(ctx, JacobianWrtVariable.kV, parent, W, W)
            expected += (Jc - Jp).T @ tau[j]
        np.testing.assert_allclose(sk.torque_to_generalized(R, tau), expected[6:], atol=1e-12)
        np.testing.assert_allclose(expected[:6], 0.0, atol=1e-12)


def test_joint_coordinates_and_relative_rotations_round_trip(bip):
    plant, model, sk = bip
    ctx, q = random_pose(plant, sk)
    R, p = body_arrays(plant, ctx, model, sk)
    R_rel = sk.relative_rotations(R)
    np.testing.assert_allclose(sk.rotations_to_q(R_rel), q[7:], atol=1e-12)
    np.testing.assert_allclose(sk.q_to_rotations(q[7:]), R_rel, atol=1e-12)
    frames = np.array([plant.GetFrameByName(f"{n}_parent").CalcPoseInWorld(ctx).translation() for n in sk.joint_names])
    np.testing.assert_allclose(sk.joint_positions_world(R, p), frames, atol=1e-12)


def test_limits_and_effort_arrays_follow_the_plant_coordinate_order(bip):
    _, model, sk = bip
    for spec in model.spec.joints:
        sl = model.position_slice(spec.name)
        k = slice(sl.start - 7, sl.stop - 7)
        np.testing.assert_array_equal(sk.lower[k], spec.lower)
        np.testing.assert_array_equal(sk.upper[k], spec.upper)
        assert np.all(sk.effort[k] == spec.effort_limit)


def _converter():
    return load_tool("convert_cartwheel_controller")


def test_cartwheel_to_drake_axes_and_per_axis_vectors():
    conv = _converter()
    assert conv.to_drake([1, 0, 0]) == [0.0, 1.0, 0.0]  # lateral (left) -> y
    assert conv.to_drake([0, 1, 0]) == [0.0, 0.0, 1.0]  # up -> z
    assert conv.to_drake([0, 0, 1]) == [1.0, 0.0, 0.0]  # forward -> x
    # A proper rotation: the cross product is preserved, so angle signs carry over.
    a, b = np.array([0.3, -0.2, 0.9]), np.array([-0.5, 0.4, 0.1])
    np.testing.assert_allclose(conv.to_drake(np.cross(a, b)), np.cross(conv.to_drake(a), conv.to_drake(b)))
    # Per-axis scale (1, 0.66, 1) of the hips: the twist (Cartwheel y = up) lands on Drake z.
    assert conv.to_drake([1, 0.66, 1]) == [1.0, 1.0, 0.66]
    comp = conv.convert_component({"rotationAxis": [0, 0, 1], "reverseOnStance": "LEFT", "baseTrajectory": [[0.1, 0.2]]}, "test")
    assert comp == {"axis": [1.0, 0.0, 0.0], "knots": [[0.1, -0.2]]}  # written for right stance -> negated
    with pytest.raises(SystemExit):
        conv.convert_component({"rotationAxis": [1, 0, 0], "reverseOnStance": "LEFT", "baseTrajectory": [[0.1, 0.2]]}, "test")


def test_committed_controllers_match_the_converter(tmp_path):
    conv = _converter()
    ref_dir = ROOT / "third_party" / "cartwheel-3d"
    conv.main(["--reference", str(ref_dir), "--out", str(tmp_path)])
    for f in tmp_path.glob("*.yaml"):
        assert f.read_text() == (ROOT / "controllers" / f.name).read_text(), f.name


def test_walking_start_pose_has_the_stance_foot_flat_and_the_swing_toes_clear(bip):
    from pydrake.geometry import SceneGraph
    from pydrake.systems.framework import DiagramBuilder

    from hydrowalk.model.poses import set_start_state

    builder = DiagramBuilder()
    plant = builder.AddSystem(MultibodyPlant(5e-4))
    sg = builder.AddSystem(SceneGraph())
    plant.RegisterAsSourceForSceneGraph(sg)
    model = add_character(plant, load_character(), sg)
    plant.Finalize()
    ctx = plant.CreateDefaultContext()
    set_start_state(plant, ctx, model, "walking", sagittal_velocity=0.7)

    def lowest(name):
        X = plant.EvalBodyPoseInWorld(ctx, model.bodies[name])
        return min((X @ np.asarray(s.center, float))[2] - s.radius for s in model.spec.body(name).contact)

    assert abs(lowest("l_foot")) < 1e-9
    R = plant.EvalBodyPoseInWorld(ctx, model.bodies["l_foot"]).rotation().matrix()
    np.testing.assert_allclose(R, np.eye(3), atol=1e-9)
    assert lowest("r_foot") > 0.02
    assert lowest("r_toes") > 0.02
    assert lowest("l_toes") > -1e-3
