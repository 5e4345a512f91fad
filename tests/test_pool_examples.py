"""The two pool examples (models hydrowalk did not build) against closed forms: Archimedes draft,
righting moment of a wall-sided box, capsizing when the metacentre is below the centre of mass,
terminal velocity of a sinking block, and buoyancy, drag and floor load of a quadruped in a current."""

import json
import math

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix

from hydrowalk.examples.pool_example import build_pool_example, load_pool_example, run_pool_example

RHO, G = 1000.0, 9.81


@pytest.fixture(scope="module")
def hulls():
    example, path = load_pool_example("floating_hulls")
    return build_pool_example(example, path)


def _liquid_at(built, poses: dict[str, RigidTransform]):
    context = built.diagram.CreateDefaultContext()
    plant_context = built.plant.GetMyMutableContextFromRoot(context)
    for name, X in poses.items():
        built.plant.SetFreeBodyPose(plant_context, built.plant.GetBodyByName(name), X)
    liquid_context = built.liquid.GetMyContextFromRoot(context)
    names = built.liquid.body_names
    port = built.liquid.GetOutputPort
    volume = dict(zip(names, port("immersed_volume").Eval(liquid_context), strict=True))
    force = dict(zip(names, np.reshape(port("buoyancy_force").Eval(liquid_context), (-1, 3)), strict=True))
    centre = dict(zip(names, np.reshape(port("buoyancy_center").Eval(liquid_context), (-1, 3)), strict=True))
    return volume, force, centre


HULLS = {"hull": (2.0, 1.0, 0.6, 400.0), "column": (0.4, 0.4, 1.6, 128.0)}
SURFACE = 3.0


def _heeled_pose(length: float, beam: float, height: float, mass: float, heel: float) -> RigidTransform:
    """Box centre placed so the upright waterplane's centre line stays on the surface after heeling about x."""
    draft = mass / (RHO * length * beam)
    waterline_in_body = np.array([0.0, 0.0, draft - height / 2])
    R = RotationMatrix.MakeXRotation(heel)
    return RigidTransform(R, np.array([0.0, 0.0, SURFACE]) - R.multiply(waterline_in_body))


@pytest.mark.parametrize("body", ["hull", "column"])
def test_archimedes_draft(hulls, body):
    length, beam, height, mass = HULLS[body]
    volume, force, centre = _liquid_at(hulls, {body: _heeled_pose(length, beam, height, mass, 0.0)})
    draft = mass / (RHO * length * beam)
    assert volume[body] == pytest.approx(mass / RHO, rel=1e-12)
    assert force[body][2] == pytest.approx(mass * G, rel=1e-12)
    assert centre[body][2] == pytest.approx(SURFACE - draft / 2, abs=1e-12)


@pytest.mark.parametrize("body, heel", [("hull", 0.1745), ("hull", 0.08), ("column", 0.0873), ("column", 0.03)])
def test_righting_moment_of_a_wall_sided_box(hulls, body, heel):
    """GZ = sin(phi) (GM + BM tan^2(phi) / 2), GM = KB + BM - KG, BM = B^2 / (12 T): the barge's is
    positive (it rights itself), the column's negative (its metacentre is below its COM: it capsizes)."""
    length, beam, height, mass = HULLS[body]
    X = _heeled_pose(length, beam, height, mass, heel)
    volume, force, centre = _liquid_at(hulls, {body: X})
    draft = mass / (RHO * length * beam)
    bm = beam**2 / (12 * draft)
    gm = draft / 2 + bm - height / 2
    gz = math.sin(heel) * (gm + 0.5 * bm * math.tan(heel) ** 2)
    # Moment of buoyancy about the COM (the box centre), about world x; restoring means opposite to the heel.
    moment = np.cross(centre[body] - X.translation(), force[body])[0]
    assert volume[body] == pytest.approx(mass / RHO, rel=1e-12)
    assert moment == pytest.approx(-mass * G * gz, rel=1e-9)
    assert (moment < 0) == (body == "hull")


@pytest.fixture(scope="module")
def hulls_run(hulls):
    return run_pool_example(hulls)


def test_barge_settles_at_its_draft_and_rolls_back_upright_with_the_closed_form_period(hulls_run):
    s = hulls_run["models"]["barge"]["series"]
    t, z, roll = (np.asarray(s[k]) for k in ("time", "height", "roll"))
    length, beam, height, mass = HULLS["hull"]
    draft = mass / (RHO * length * beam)
    assert np.mean(z[t > 3.0]) == pytest.approx(SURFACE - draft + height / 2, abs=0.005)
    assert np.max(np.abs(roll)) == pytest.approx(0.17453292519943295)
    assert np.max(np.abs(roll[t > 5.0])) < 0.5 * np.max(np.abs(roll[t < 1.0]))
    # Small-roll period 2 pi sqrt(Ixx / (m g GM)) (no added mass in this liquid model).
    bm = beam**2 / (12 * draft)
    gm = draft / 2 + bm - height / 2
    ixx = mass * (beam**2 + height**2) / 12
    period = 2 * math.pi * math.sqrt(ixx / (mass * G * gm))
    crossings = t[1:][np.diff(np.sign(roll)) != 0]
    measured = 2 * np.mean(np.diff(crossings))
    assert measured == pytest.approx(period, rel=0.08)


def test_column_capsizes(hulls_run):
    roll = np.asarray(hulls_run["models"]["column"]["series"]["roll"])
    assert abs(roll[0]) == pytest.approx(0.08726646259971647)
    assert abs(roll[-1]) > 1.2


def test_block_sinks_at_its_terminal_velocity(hulls_run):
    """Falling flat, only the bottom face meets the flow: v(t) = v_t tanh(g' t / v_t) with
    v_t = sqrt(2 (m - rho V) g / (rho Cd A)) and g' = (m - rho V) g / m."""
    s = hulls_run["models"]["sinker"]["series"]
    t, w = np.asarray(s["time"]), np.asarray(s["vertical_speed"])
    mass, volume, area = 8.0, 0.2 * 0.2 * 0.1, 0.2 * 0.2
    excess = (mass - RHO * volume) * G
    terminal = math.sqrt(2 * excess / (RHO * 1.0 * area))
    for when in (0.3, 0.6, 1.0, 1.5):
        k = int(np.argmin(np.abs(t - when)))
        expected = terminal * math.tanh(excess / mass * t[k] / terminal)
        assert -w[k] == pytest.approx(expected, rel=0.01), when
    assert hulls_run["models"]["sinker"]["position"][2] == pytest.approx(0.05, abs=0.002), "it rests on the floor"


@pytest.fixture(scope="module")
def quadruped():
    example, path = load_pool_example("quadruped_in_current")
    built = build_pool_example(example, path)
    return example, built, run_pool_example(built)


def test_quadruped_stands_in_the_current_with_closed_form_buoyancy_and_drag(quadruped):
    example, _, m = quadruped
    assert m["status"] == "ok"
    q = m["models"]["quadruped"]
    assert abs(q["position"][0]) < 0.01 and q["position"][2] == pytest.approx(0.57, abs=0.002), "it stands"
    h, v = example.liquid.height, example.liquid.current[0]
    hip_z = q["position"][2] - 0.05  # legs straight: hips 0.05 below the torso centre
    buoyancy = drag = 0.0
    for name, body in m["bodies"].items():
        if name.endswith("shin"):  # wholly wet: r 0.025, cylinder 0.22
            r, length = 0.025, 0.22
            volume = math.pi * r * r * length + 4 / 3 * math.pi * r**3
            frontal = 2 * r * length + math.pi * r * r
        elif name.endswith("thigh"):  # r 0.03, cylinder from hip - 0.22 up; wet below h
            r = 0.03
            wet = h - (hip_z - 0.22)
            volume = math.pi * r * r * wet + 2 / 3 * math.pi * r**3
            frontal = 2 * r * wet + math.pi * r * r / 2
        else:
            assert body["immersed_volume"] == 0.0
            continue
        assert body["immersed_volume"] == pytest.approx(volume, rel=2e-3), name
        buoyancy += RHO * G * volume
        drag += 0.5 * RHO * v * v * frontal  # projected area times dynamic pressure, Cd = 1
    assert m["total_buoyancy"] == pytest.approx(buoyancy, rel=2e-3)
    assert m["total_drag"][0] == pytest.approx(drag, rel=0.03)
    # The floor carries the weight less the buoyancy.
    assert m["ground_normal_force"] == pytest.approx(m["total_mass"] * G - m["total_buoyancy"], rel=0.005)


def test_per_body_element_size_reaches_the_bodies(quadruped):
    _, built, _ = quadruped
    counts = dict(zip(built.liquid.body_names, built.liquid.elements_per_body, strict=True))
    # Finer elements on the thighs (0.004 m) than on the shins (0.01 m), areas still the exact surface.
    assert counts["front_left_thigh"] > 4 * counts["front_left_shin"]
    thigh = built.liquid.surface_elements(built.liquid.body_names.index("front_left_thigh"))
    assert thigh.areas.sum() == pytest.approx(2 * math.pi * 0.03 * 0.19 + 4 * math.pi * 0.03**2, rel=1e-9)


def test_cli_runs_an_example_and_rejects_unknown_ones(tmp_path, capsys):
    from hydrowalk.cli import main

    out = tmp_path / "m.json"
    assert main(["example", "floating_hulls", "--duration", "0.05", "--metrics", str(out), "--quiet"]) == 0
    metrics = json.loads(out.read_text())
    assert metrics["status"] == "ok" and metrics["sim_time"] == pytest.approx(0.05)
    assert main(["example", "no_such_example"]) == 2
    assert "no_such_example" in capsys.readouterr().err


def test_start_of_an_unknown_instance_is_a_config_error(tmp_path):
    from hydrowalk.errors import ConfigError

    example, path = load_pool_example("floating_hulls")
    example.starts["ghost"] = example.starts["barge"]
    with pytest.raises(ConfigError, match=r"starts\.ghost"):
        build_pool_example(example, path)
