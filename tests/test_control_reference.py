"""Reference controller format: Catmull-Rom, mirroring, validation."""

from pathlib import Path

import numpy as np
import pytest

from hydrowalk.control.reference import (
    ROLES,
    CompiledReference,
    Component,
    JointTrajectory,
    KnotTable,
    ReferenceController,
    catmull_rom,
    load_reference,
    mirror_rotations,
    validate_reference,
)
from hydrowalk.control.skeleton import axis_angle_to_matrix
from hydrowalk.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]
KNOTS = [[0.1, 0.5], [0.3, -0.2], [0.6, 0.4], [0.9, 0.0]]


def hermite(p0, p1, p2, p3, s):
    m1, m2 = 0.5 * (p2 - p0), 0.5 * (p3 - p1)
    return p1 * (2 * s**3 - 3 * s**2 + 1) + m1 * (s**3 - 2 * s**2 + s) + p2 * (-2 * s**3 + 3 * s**2) + m2 * (s**3 - s**2)


def test_catmull_rom_hits_the_knots_holds_outside_and_matches_hermite_between():
    for x, y in KNOTS:
        assert catmull_rom(KNOTS, x) == pytest.approx(y, abs=1e-12)
    assert catmull_rom(KNOTS, 0.0) == pytest.approx(0.5)
    assert catmull_rom(KNOTS, 1.0) == pytest.approx(0.0)
    # Second segment (0.3 -> 0.6), neighbours 0.1 and 0.9.
    s = (0.4 - 0.3) / 0.3
    assert catmull_rom(KNOTS, 0.4) == pytest.approx(hermite(0.5, -0.2, 0.4, 0.0, s), abs=1e-12)
    # First segment: p0 repeats p1; last segment: p3 repeats p2.
    s = (0.2 - 0.1) / 0.2
    assert catmull_rom(KNOTS, 0.2) == pytest.approx(hermite(0.5, 0.5, -0.2, 0.4, s), abs=1e-12)
    s = (0.8 - 0.6) / 0.3
    assert catmull_rom(KNOTS, 0.8) == pytest.approx(hermite(-0.2, 0.4, 0.0, 0.0, s), abs=1e-12)


def test_knot_table_evaluates_many_curves_at_once():
    curves = [np.array(KNOTS), np.array([[0.5, 2.0]]), np.array([[0.0, 0.0], [1.0, 1.0]])]
    table = KnotTable(curves)
    for t in (0.0, 0.15, 0.45, 0.75, 1.0):
        values = table.catmull_rom(t)
        assert values[0] == pytest.approx(catmull_rom(KNOTS, t))
        assert values[1] == pytest.approx(2.0)
    np.testing.assert_allclose(table.linear(0.25)[2], 0.25)


def test_mirroring_flips_the_roll_and_yaw_components_and_keeps_pitch():
    w = np.array([[0.3, -0.2, 0.5]])
    R = axis_angle_to_matrix(w)
    np.testing.assert_allclose(mirror_rotations(R), axis_angle_to_matrix(np.array([[-0.3, -0.2, -0.5]])), atol=1e-12)


def test_compiled_reference_composes_components_later_applied_last():
    ref = ReferenceController(
        trajectories=[
            JointTrajectory(
                joint="swing_hip",
                components=[Component(axis=[0, 0, 1], knots=[[0.0, 0.3]]), Component(axis=[0, 1, 0], knots=[[0.0, -0.4]])],
            )
        ]
    )
    c = CompiledReference(ref)
    R = c.role_rotations(0.5, np.zeros(2), np.zeros(2))[ROLES.index("swing_hip")]
    expected = axis_angle_to_matrix(np.array([[0, -0.4, 0]]))[0] @ axis_angle_to_matrix(np.array([[0, 0, 0.3]]))[0]
    np.testing.assert_allclose(R, expected, atol=1e-12)
    np.testing.assert_allclose(c.role_rotations(0.5, np.zeros(2), np.zeros(2))[ROLES.index("stance_knee")], np.eye(3))


def test_balance_feedback_adds_cd_d_plus_cv_v():
    ref = load_reference(ROOT / "controllers" / "bip_walk_simbicon.yaml")
    c = CompiledReference(ref)
    base = c.component_angles(0.3, np.zeros(2), np.zeros(2))
    moved = c.component_angles(0.3, np.array([0.1, 0.0]), np.array([0.5, 0.0]))
    k = np.flatnonzero((c.fb[:, 0] != 0) & (c.fb_axis == 0))
    np.testing.assert_allclose(moved[k] - base[k], c.fb[k, 0] * 0.1 + c.fb[k, 1] * 0.5)


@pytest.mark.parametrize("name", ["bip_walk_simbicon", "bipv3_walk_ikvmc"])
def test_converted_controllers_load_with_the_paper_gains(name):
    ref = load_reference(ROOT / "controllers" / f"{name}.yaml")
    assert ref.step_time > 0
    if name == "bip_walk_simbicon":
        assert (ref.gains["l_hip"].kp, ref.gains["l_hip"].kd) == (300.0, 30.0)
        assert (ref.gains["l_ankle"].kp, ref.gains["l_ankle"].kd) == (75.0, 10.0)
        assert ref.gains["root"].kp == 3000.0
    assert CompiledReference(ref).knot_values().size > 10


def test_unknown_joint_and_bad_knots_are_config_errors(tmp_path):
    text = (ROOT / "controllers" / "bip_walk_simbicon.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("joint: swing_knee", "joint: swing_elbowz", 1))
    with pytest.raises(ConfigError, match=r"bad.yaml: trajectories\[\d+\]\.joint: 'swing_elbowz'; allowed: root, pelvis_torso"):
        load_reference(bad)
    ref = load_reference(ROOT / "controllers" / "bip_walk_simbicon.yaml")
    ref.trajectories[1].components[0].knots = [[0.5, 0.1], [0.2, 0.3]]
    with pytest.raises(ConfigError, match="strictly increasing"):
        validate_reference(ref, "x.yaml")
    ref.trajectories[1].components[0].knots = [[0.5, 0.1], [1.5, 0.3]]
    with pytest.raises(ConfigError, match=r"must lie in \[0, 1\]"):
        validate_reference(ref, "x.yaml")
    ref = load_reference(ROOT / "controllers" / "bip_walk_simbicon.yaml")
    ref.gains["l_wrist"] = ref.gains["l_hip"]
    with pytest.raises(ConfigError, match=r"gains\.l_wrist: unknown joint; allowed"):
        validate_reference(ref, "x.yaml")
