"""!PoseTargets alone: given reference angles, the joint targets put each child body where the
composed rotations say (checked with the plant's own kinematics), mirrored in right stance."""

import numpy as np
import pytest
from pydrake.common.eigen_geometry import AngleAxis
from pydrake.math import RollPitchYaw, RotationMatrix

from hydrowalk.control.pose_targets import JointTargetLayout, PoseTargets
from hydrowalk.control.reference import ROLES, load_reference, role_joint
from tests.blocks.harness import REFERENCE, build_alone, pose_plant, sensors_of

MIRROR = np.diag([1.0, -1.0, 1.0])


@pytest.fixture(scope="module")
def alone():
    return build_alone(PoseTargets(heading=0.2))


def role_rotations(ref, angles: np.ndarray) -> dict[str, np.ndarray]:
    """Per role, the product R_n ... R_1 of its components (file order, later applied last)."""
    R = {r: np.eye(3) for r in ROLES}
    k = 0
    for t in ref.trajectories:
        for c in t.components:
            axis = np.asarray(c.axis, float) / np.linalg.norm(c.axis)
            R[t.joint] = AngleAxis(angles[k], axis).rotation() @ R[t.joint]
            k += 1
    return R


@pytest.mark.parametrize("stance", [0, 1])
def test_targets_reproduce_the_composed_rotations_through_the_plant(alone, stance):
    ref = load_reference(REFERENCE)
    plant, model, ctx_p = alone.plant, alone.model, alone.plant_context
    rng = np.random.default_rng(stance)
    n_comp = sum(len(t.components) for t in ref.trajectories)
    angles = rng.uniform(-0.25, 0.25, n_comp)
    pose_plant(alone, q_extra=rng.normal(0, 0.05, plant.num_positions() - 7))
    q0 = plant.GetPositions(ctx_p).copy()
    sk = alone.system.skeleton
    ctx = alone.context()
    alone.fix(ctx, sensors=sensors_of(alone, sk), gait_phase=[stance, 0.4, 0, 0], reference_angles=angles)
    out = alone.eval(ctx, "joint_targets")
    L = JointTargetLayout(sk.n_dofs, sk.n_joints)
    R_roles = role_rotations(ref, angles)
    pelvis = plant.EvalBodyPoseInWorld(ctx_p, model.root).rotation().matrix()
    yaw = RollPitchYaw(RotationMatrix(pelvis)).yaw_angle()
    Rh = RotationMatrix.MakeZRotation(yaw).matrix()
    checked = 0
    for role in ROLES[1:]:
        name = role_joint(role, stance)
        joint = model.joints[name]
        target = R_roles[role] if stance == 0 else MIRROR @ R_roles[role] @ MIRROR
        sl = model.position_slice(name)
        q_t = out[L.q][sl.start - 7 : sl.stop - 7]
        lo, hi = joint.position_lower_limits(), joint.position_upper_limits()
        if np.any(q_t <= lo + 1e-9) or np.any(q_t >= hi - 1e-9) or type(joint).__name__ == "UniversalJoint":
            continue  # clamped at a limit, or a 2-DOF joint: the rotation is not reachable by design
        q = q0.copy()
        q[sl] = q_t
        plant.SetPositions(ctx_p, q)
        R_P = plant.EvalBodyPoseInWorld(ctx_p, joint.parent_body()).rotation().matrix()
        R_C = plant.EvalBodyPoseInWorld(ctx_p, joint.child_body()).rotation().matrix()
        character = out[L.character][sk.j(name)] > 0.5
        np.testing.assert_allclose(R_C if character else R_P.T @ R_C, Rh @ target if character else target, atol=1e-9, err_msg=name)
        checked += 1
    plant.SetPositions(ctx_p, q0)
    assert checked >= 8
    root = R_roles["root"] if stance == 0 else MIRROR @ R_roles["root"] @ MIRROR
    np.testing.assert_allclose(out[L.root].reshape(3, 3), RotationMatrix.MakeZRotation(0.2).matrix() @ root, atol=1e-12)
    active = out[L.active]
    assert active[sk.j(("l_hip", "r_hip")[stance])] == 0.0 and active.sum() == sk.n_joints - 1
    np.testing.assert_array_equal(out[L.v], 0.0)


def test_without_reference_angles_the_block_reads_the_reference_itself(alone):
    """Unconnected ``reference_angles``: the same targets as when the reference's own angles at
    the phase are fed in (those come from !SingleReference, tested by hand there)."""
    from hydrowalk.control.single_reference import SingleReference

    single = build_alone(SingleReference())
    pose_plant(alone)
    sensors = sensors_of(alone, alone.system.skeleton)
    phase = [0, 0.63, 0, 0]
    sctx = single.context()
    single.fix(sctx, sensors=sensors, gait_phase=phase)
    angles = single.eval(sctx, "reference_angles")
    a, b = alone.context(), alone.context()
    alone.fix(a, sensors=sensors, gait_phase=phase)
    alone.fix(b, sensors=sensors, gait_phase=phase, reference_angles=angles)
    np.testing.assert_allclose(alone.eval(a, "joint_targets"), alone.eval(b, "joint_targets"), atol=1e-12)
