"""Parameter vector <-> reference YAML: the round trip is exact; only free knots move."""

import numpy as np
import pytest

from hydrowalk.control.reference import load_reference
from hydrowalk.errors import ConfigError
from hydrowalk.optimize.gait_params import FreeKnots, bounds, parameter_vector, with_parameters, write_reference
from hydrowalk.scenario import resolve_resource

REF = resolve_resource("bip_walk_simbicon", "controllers")


def test_vector_yaml_round_trip_is_exact(tmp_path):
    ref = load_reference(REF)
    free = FreeKnots()
    x0 = parameter_vector(ref, free)
    assert len(x0) > 10
    x = x0 + np.random.default_rng(0).normal(0.0, 0.1, x0.size) / 3.0
    path = tmp_path / "candidate.yaml"
    write_reference(with_parameters(ref, free, x), path, header="test")
    back = load_reference(path)
    assert np.array_equal(parameter_vector(back, free), x)
    # Everything not free is untouched.
    other = FreeKnots(roles=["swing_hip", "swing_knee", "stance_shoulder"], swing_foot_height=False)
    assert np.array_equal(parameter_vector(back, other), parameter_vector(ref, other))
    assert back.gains == ref.gains and back.step_time == ref.step_time


def test_bounds_bracket_the_start():
    ref = load_reference(REF)
    lo, hi = bounds(ref, FreeKnots())
    x0 = parameter_vector(ref, FreeKnots())
    assert np.all(lo <= x0) and np.all(x0 <= hi)


def test_unknown_role_is_one_line():
    with pytest.raises(ConfigError) as info:
        parameter_vector(load_reference(REF), FreeKnots(roles=["stance_hipp"]))
    assert "stance_hipp" in str(info.value) and "stance_hip" in str(info.value)


def test_optimizing_a_variant_writes_a_variant_that_merges_back_to_the_candidate(tmp_path):
    """``hydrowalk optimize --start walk_v*_h*``: the variant is merged onto the diagram's standard,
    optimized as a complete reference, and written back as a variant of that standard."""
    from hydrowalk.control.reference_set import load_variant, merge_variant
    from hydrowalk.optimize.gait_params import variant_of, write_variant
    from hydrowalk.optimize.gait_problem import OptimizationConfig
    from hydrowalk.optimize.run import start_reference
    from hydrowalk.scenario import load_scenario

    scenario = load_scenario("diagrams/paper_optimize.yaml")
    config = OptimizationConfig()
    start_path = resolve_resource("walk_v0.7_h0.50", "controllers")
    start, roles = start_reference(start_path, scenario, config)
    standard = load_reference(REF)
    assert roles is not None and set(config.free.roles) <= roles
    # The merged start holds the variant's knots where it has them and the standard's elsewhere.
    variant = load_variant(start_path)
    root = next(t for t in start.trajectories if t.joint == "root")
    assert root == next(t for t in variant.trajectories if t.joint == "root")
    swing_hip = next(t for t in start.trajectories if t.joint == "swing_hip")
    assert swing_hip == next(t for t in standard.trajectories if t.joint == "swing_hip")
    x = parameter_vector(start, config.free) + 0.01
    candidate = with_parameters(start, config.free, x)
    path = tmp_path / "walk_v0.7_h0.75.yaml"
    write_variant(variant_of(candidate, roles, 0.7, 0.75), path, header="Optimized by: test")
    assert path.read_text().startswith("# Optimized by: test")
    back = load_variant(path)
    assert (back.speed, back.water_height) == (0.7, 0.75)
    merged = merge_variant(standard, back, str(path))
    assert np.array_equal(parameter_vector(merged, config.free), x)
    assert merged.trajectories == candidate.trajectories and merged.swing_foot == candidate.swing_foot


def test_a_complete_reference_starts_as_itself():
    from hydrowalk.optimize.gait_problem import OptimizationConfig
    from hydrowalk.optimize.run import start_reference
    from hydrowalk.scenario import load_scenario

    ref, roles = start_reference(REF, load_scenario("diagrams/paper_optimize.yaml"), OptimizationConfig())
    assert roles is None and ref == load_reference(REF)
