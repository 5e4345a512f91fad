"""The controller's compiled kernels against independent expectations, on random inputs: Drake's
own rotation conversions and kinematics, Catmull-Rom written out as Hermite segments, and the
reference angles evaluated by hand from the reference file."""

import copy
from pathlib import Path

import numpy as np
import pytest
from pydrake.common.eigen_geometry import AngleAxis
from pydrake.math import RollPitchYaw, RotationMatrix

from hydrowalk.control.reference import ROLES, CompiledReference, KnotTable, ReferenceStack, load_reference
from hydrowalk.control.rotations import (
    axis_angle_to_matrix3,
    matmul3,
    matmul3_nt,
    matmul3_tn,
    matrix_to_rpy,
    matrix_to_rpy3,
    rotation_log,
    rotation_log3,
    rpy_to_matrix,
    rpy_to_matrix3,
)
from hydrowalk.control.skeleton import axis_angle_to_matrix
from tests.blocks.harness import expected_angles, hermite_catmull_rom

ROOT = Path(__file__).resolve().parents[1]
TOL = 1e-10


def random_rotations(rng, n: int) -> list[RotationMatrix]:
    return [RotationMatrix(RollPitchYaw(rng.uniform([-np.pi, -1.5, -np.pi], [np.pi, 1.5, np.pi]))) for _ in range(n)]


def drake_log(R: RotationMatrix) -> np.ndarray:
    aa = R.ToAngleAxis()
    return aa.axis() * aa.angle()


def test_rotation_kernels_and_their_batched_forms_match_drake():
    rng = np.random.default_rng(1)
    rotations = random_rotations(rng, 200)
    R = np.array([r.matrix() for r in rotations])
    out, v, M = np.empty((3, 3)), np.empty(3), np.empty((3, 3))
    rpy_batch, log_batch = matrix_to_rpy(R), rotation_log(R)
    for i, r in enumerate(rotations):
        rpy = RollPitchYaw(r).vector()
        matrix_to_rpy3(R[i], v)
        np.testing.assert_allclose(v, rpy, atol=TOL)
        np.testing.assert_allclose(rpy_batch[i], rpy, atol=TOL)
        rpy_to_matrix3(*rpy, out)
        np.testing.assert_allclose(out, R[i], atol=TOL)
        rotation_log3(R[i], v)
        np.testing.assert_allclose(v, drake_log(r), atol=1e-8)
        np.testing.assert_allclose(log_batch[i], drake_log(r), atol=1e-8)
        w = drake_log(r)
        axis_angle_to_matrix3(*w, out)
        np.testing.assert_allclose(out, R[i], atol=TOL)
        matmul3(R[i], R[i - 1], M)
        np.testing.assert_allclose(M, (r @ rotations[i - 1]).matrix(), atol=TOL)
        matmul3_tn(R[i], R[i - 1], M)
        np.testing.assert_allclose(M, (r.inverse() @ rotations[i - 1]).matrix(), atol=TOL)
        matmul3_nt(R[i], R[i - 1], M)
        np.testing.assert_allclose(M, (r @ rotations[i - 1].inverse()).matrix(), atol=TOL)
    np.testing.assert_allclose(rpy_to_matrix(rpy_batch), R, atol=TOL)
    np.testing.assert_allclose(axis_angle_to_matrix(log_batch), R, atol=1e-8)


@pytest.mark.parametrize("angle", [0.0, 1e-9, 1e-4, 1.0, np.pi - 1e-7, np.pi])
def test_rotation_log_near_zero_and_pi(angle):
    rng = np.random.default_rng(2)
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    R = AngleAxis(angle, axis).rotation()
    v = np.empty(3)
    rotation_log3(np.ascontiguousarray(R), v)
    np.testing.assert_allclose(rotation_log(R[None])[0], v, atol=TOL)
    if angle < 3.0:
        np.testing.assert_allclose(v, axis * angle, atol=1e-9)
    else:  # near pi the sign of the axis is free and the axis comes from the symmetric part (~sqrt(eps))
        assert np.linalg.norm(v) == pytest.approx(angle, abs=1e-6)
        np.testing.assert_allclose(AngleAxis(np.linalg.norm(v), v / np.linalg.norm(v)).rotation(), R, atol=1e-6)


def test_skeleton_coordinates_match_the_plants_kinematics(bip):
    plant, model, sk = bip
    rng = np.random.default_rng(3)
    ctx = plant.CreateDefaultContext()
    for _ in range(10):
        q = plant.GetPositions(ctx).copy()
        q[7:] = rng.uniform(-1.2, 1.2, sk.n_dofs)
        plant.SetPositions(ctx, q)
        R = np.array([plant.EvalBodyPoseInWorld(ctx, model.bodies[n]).rotation().matrix() for n in sk.body_names])
        R_rel = np.transpose(R[sk.parent], (0, 2, 1)) @ R[sk.child]
        np.testing.assert_allclose(sk.q_to_rotations(q[7:]), R_rel, atol=TOL)
        np.testing.assert_allclose(sk.rotations_to_q(R_rel), q[7:], atol=1e-9)


def test_spline_tables_are_catmull_rom_and_linear_by_hand():
    rng = np.random.default_rng(5)
    curves = []
    for m in (1, 2, 3, 5, 8):
        x = np.sort(rng.uniform(0, 1, m)) + np.arange(m) * 1e-3
        curves.append(np.column_stack([x, rng.normal(size=m)]))
    table = KnotTable(curves)
    for t in np.concatenate([rng.uniform(-0.2, 1.2, 50), [c[0, 0] for c in curves], [c[-1, 0] for c in curves]]):
        expected = [hermite_catmull_rom(c, t) for c in curves]
        np.testing.assert_allclose(table.catmull_rom(float(t)), expected, atol=TOL)
        np.testing.assert_allclose(table.catmull_rom(np.full(len(curves), t)), expected, atol=TOL)
        np.testing.assert_allclose(table.linear(float(t)), [np.interp(t, c[:, 0], c[:, 1]) for c in curves], atol=TOL)


def test_blended_references_are_the_weighted_sum_of_each_by_hand():
    base = load_reference(ROOT / "controllers" / "bip_walk_simbicon.yaml")
    rng = np.random.default_rng(6)
    refs = [base]
    for _ in range(3):  # the same structure, other knot values and feedback limits
        ref = copy.deepcopy(base)
        for t in ref.trajectories:
            for c in t.components:
                c.knots = [[x, y + rng.normal(0, 0.1)] for x, y in c.knots]
                if c.feedback is not None:
                    c.feedback.d_limits = sorted(rng.uniform(-0.3, 0.3, 2).tolist())
        ref.swing_foot.height = [[x, y + rng.normal(0, 0.02)] for x, y in ref.swing_foot.height]
        refs.append(ref)
    compiled = [CompiledReference(r) for r in refs]
    stack = ReferenceStack(compiled)
    for _ in range(30):
        w = rng.uniform(0, 1, len(refs)) * (rng.uniform(size=len(refs)) > 0.3)
        phi, d, v = rng.uniform(0, 1), rng.normal(0, 0.2, 2), rng.normal(0, 0.8, 2)
        expected = sum((w[k] * expected_angles(refs[k], phi, d, v) for k in range(len(refs))), np.zeros(compiled[0].n_components))
        np.testing.assert_allclose(stack.blend_angles(w, phi, d, v), expected, atol=TOL)
        phi1 = min(phi + 0.01, 1.0)
        swing = sum(
            w[k] * np.array([hermite_catmull_rom(c, p) for p in (phi, phi1) for c in (r.swing_foot.height, r.swing_foot.horizontal)])
            for k, r in enumerate(refs)
        )
        np.testing.assert_allclose(stack.blend_swing(w, phi, phi1), swing, atol=TOL)
        # One reference: its angles, and the role rotations as products of Drake's axis-angle rotations.
        angles = compiled[0].component_angles(phi, d, v)
        np.testing.assert_allclose(angles, expected_angles(base, phi, d, v), atol=TOL)
        R = {r: np.eye(3) for r in ROLES}
        k = 0
        for t in base.trajectories:
            for c in t.components:
                R[t.joint] = AngleAxis(angles[k], np.asarray(c.axis, float) / np.linalg.norm(c.axis)).rotation() @ R[t.joint]
                k += 1
        np.testing.assert_allclose(compiled[0].compose(angles), np.array([R[r] for r in ROLES]), atol=TOL)


@pytest.mark.parametrize("n", [1, 7, 8, 15, 16, 23, 128])
def test_pairwise_sum_is_numpys_sum_to_the_bit(n):
    """``pairwise_sum`` (the PD's buoyancy sum) equals np.sum of the same strided elements exactly,
    for counts below, at and above numpy's eight partial sums, on values of mixed magnitude."""
    from hydrowalk.control.pd_tracking import pairwise_sum

    rng = np.random.default_rng(n)
    for _ in range(200):
        x = rng.normal(size=3 * n) * 10.0 ** rng.uniform(-3, 3, size=3 * n)
        assert pairwise_sum(x, 2, n, 3) == np.sum(x.reshape(-1, 3)[:, 2])
    assert pairwise_sum(np.zeros(3 * n), 2, n, 3) == 0.0
