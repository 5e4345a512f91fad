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
