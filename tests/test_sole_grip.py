"""The yaw torque a Bip sole holds before it spins, against the Coulomb limit mu sum_i N_i r_i."""

import pytest

from hydrowalk.bench.sole_grip import measure_yaw_grip, sole_spheres


def test_the_flat_sole_holds_its_coulomb_limit_and_one_sphere_holds_nothing():
    spheres = sole_spheres()
    flat = measure_yaw_grip(spheres, 400.0)
    # Four spheres of equal load at 7.4 cm from the middle: 0.8 x 400 N x 0.0738 m = 23.6 N m.
    assert sum(flat.sphere_loads) == pytest.approx(400.0, rel=1e-3)
    assert flat.coulomb_limit == pytest.approx(0.8 * 400.0 * (0.065**2 + 0.035**2) ** 0.5, rel=0.01)
    assert flat.held_torque == pytest.approx(flat.coulomb_limit, rel=0.03)
    # A point contact has no torsional friction: a sole on one sphere turns under almost any torque.
    edge = measure_yaw_grip(spheres, 400.0, gripping=[True, False, False, False])
    assert edge.coulomb_limit == pytest.approx(0.0, abs=1e-9)
    assert edge.held_torque < 0.05 * flat.coulomb_limit
