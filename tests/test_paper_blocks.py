"""The paper's controller blocks in isolation: FixValue / Eval / compare against independent expectations."""

import math
from pathlib import Path

import numpy as np
import pytest
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.tree import BodyIndex, MultibodyForces

from hydrowalk.control.force_field_compensator import ForceFieldCompensator, ForceFieldCompensatorSystem
from hydrowalk.control.immersed_ipm import ImmersedIpm, ImmersedIpmSystem
from hydrowalk.control.learned_velocity_tuner import LearnedVelocityTuner, LearnedVelocityTunerSystem, catmull_rom_uniform, learn_step
from hydrowalk.control.linear_ipm import ipm_step
from hydrowalk.control.reference import CompiledReference, catmull_rom, load_reference
from hydrowalk.control.reference_combiner import BlendedReferenceSystem
from hydrowalk.control.reference_set import ReferenceVariant, check_same_structure, grid_weights, load_grid, merge_variant, square_law
from hydrowalk.control.sensors import SensorLayout, sensors_from_plant
from hydrowalk.control.skeleton import GRAVITY
from hydrowalk.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def standard():
    return load_reference(ROOT / "controllers" / "bip_walk_simbicon.yaml")


def posed(plant, model, pose="walking"):
    from hydrowalk.model.poses import pose_positions

    ctx = plant.CreateDefaultContext()
    q = pose_positions(plant, model, pose)
    q[4:7] = [0.0, 0.0, 1.0]
    plant.SetPositions(ctx, q)
    return ctx


# --- ReferenceCombiner -----------------------------------------------------------------


def test_square_law_weights_are_exact_at_the_knots_squared_between_and_clamped_outside():
    knots = np.array([0.3, 0.7])
    assert square_law(0.3, knots) == (0, 0.0)
    assert square_law(0.7, knots) == (0, 1.0)
    i, r = square_law(0.4, knots)
    assert i == 0 and r == pytest.approx(0.25**2)
    assert square_law(0.1, knots) == (0, 0.0)  # R_0 = 0 below
    assert square_law(1.2, knots) == (0, 1.0)  # R_n = 1 above
    heights = np.array([0.0, 0.25, 0.5, 0.75, 1.0])
    i, r = square_law(0.6, heights)
    assert i == 2 and r == pytest.approx(0.4**2)
    w = grid_weights(0.4, 0.6, knots, heights)
    rv, rh = 0.25**2, 0.4**2
    assert w.sum() == pytest.approx(1.0)
    assert w[0, 2] == pytest.approx((1 - rv) * (1 - rh)) and w[1, 2] == pytest.approx(rv * (1 - rh))
    assert w[0, 3] == pytest.approx((1 - rv) * rh) and w[1, 3] == pytest.approx(rv * rh)
    assert np.count_nonzero(w) == 4


def _variant(standard, speed, height, shift):
    """A variant that changes the root pitch and the swing-foot lift by ``shift``."""
    import copy

    root = copy.deepcopy(next(t for t in standard.trajectories if t.joint == "root"))
    for k in root.components[0].knots:
        k[1] += shift
    swing = copy.deepcopy(standard.swing_foot)
    swing.height = [[p, h + shift] for p, h in swing.height]
    return ReferenceVariant(name=f"v{speed}_{height}", speed=speed, water_height=height, trajectories=[root], swing_foot=swing)


def _write(tmp_path, v: ReferenceVariant) -> Path:
    from hydrowalk.yaml_io import dump_yaml

    data = {"name": v.name, "speed": v.speed, "water_height": v.water_height, "trajectories": [_traj(t) for t in v.trajectories]}
    data["swing_foot"] = {"height": v.swing_foot.height, "horizontal": v.swing_foot.horizontal}
    path = tmp_path / f"{v.name}.yaml"
    path.write_text(dump_yaml(data))
    return path


def _traj(t):
    return {
        "joint": t.joint,
        "frame": t.frame,
        "strength": t.strength,
        "components": [{"axis": c.axis, "knots": c.knots} for c in t.components],
    }


@pytest.fixture(scope="module")
def combiner(bip, standard, tmp_path_factory):
    plant, model, _ = bip
    tmp = tmp_path_factory.mktemp("grid")
    shifts = {}
    files = []
    for a, speed in enumerate((0.3, 0.7)):
        for b, height in enumerate((0.0, 0.5, 1.0)):
            shifts[(speed, height)] = 0.01 * (1 + a + 3 * b)
            files.append(_write(tmp, _variant(standard, speed, height, shifts[(speed, height)])))
    grid = load_grid(standard, files, "test")
    system = BlendedReferenceSystem(plant, model, CompiledReference(standard), grid)
    return system, shifts


def _eval_combiner(system, plant, model, sk, speed, height, phi=0.4, liquid=None):
    ctx = system.CreateDefaultContext()
    if liquid is not None:
        system.GetInputPort("liquid_state").FixValue(ctx, liquid)
    sensors = sensors_from_plant(plant, posed(plant, model), sk)
    system.GetInputPort("sensors").FixValue(ctx, sensors)
    system.GetInputPort("gait_phase").FixValue(ctx, np.array([0.0, phi, 3.0, 1.0]))
    system.GetInputPort("target").FixValue(ctx, np.array([speed, 0.0, 0.1]))
    system.GetInputPort("surface_height_at_root").FixValue(ctx, np.array([height]))
    xd = system.EvalUniquePeriodicDiscreteUpdate(ctx)
    ctx.SetDiscreteState(0, xd.get_vector(0).CopyToVector())
    system.GetInputPort("gait_phase").FixValue(ctx, np.array([0.0, phi, 3.0, 0.0]))
    return ctx, sensors


def _square_law_between_04_and_075(shifts: dict) -> float:
    """The paper's square-law blend of the variants' shifts at 0.4 m/s and 0.75 m, by hand:
    R_v = ((0.4 - 0.3) / 0.4)^2 over the speeds 0.3 and 0.7, R_h = ((0.75 - 0.5) / 0.5)^2 over the heights 0.5 and 1.0."""
    rv, rh = 0.25**2, 0.5**2
    return (
        (1 - rv) * (1 - rh) * shifts[(0.3, 0.5)]
        + rv * (1 - rh) * shifts[(0.7, 0.5)]
        + (1 - rv) * rh * shifts[(0.3, 1.0)]
        + rv * rh * shifts[(0.7, 1.0)]
    )


def test_combiner_gives_the_exact_reference_at_grid_points_and_the_square_law_between(bip, standard, combiner):
    plant, model, sk = bip
    system, shifts = combiner
    std = CompiledReference(standard)
    root_pitch = int(np.flatnonzero(std.role_of == 0)[0])  # the root's first component: pitch
    base = catmull_rom(standard.trajectories[0].components[0].knots, 0.4)
    base_h = catmull_rom(standard.swing_foot.height, 0.4)
    for (speed, height), shift in shifts.items():
        ctx, sensors = _eval_combiner(system, plant, model, sk, speed, height)
        angles = system.GetOutputPort("reference_angles").Eval(ctx)
        ref = system.grid.compiled[[0.3, 0.7].index(speed)][[0.0, 0.5, 1.0].index(height)]
        sv = SensorLayout(sk.n_bodies).unpack(sensors)
        from hydrowalk.control.pose_targets import stance_frame

        _, d, v, _ = stance_frame(sv, system.skeleton, 0)
        np.testing.assert_allclose(angles, ref.component_angles(0.4, d[:2], v[:2]), atol=1e-12)
        assert angles[root_pitch] == pytest.approx(base + shift, abs=1e-12)
        swing = system.GetOutputPort("swing_foot_reference").Eval(ctx)
        assert swing[0] == pytest.approx(base_h + shift, abs=1e-12)
    # Between: square law over speed (0.4 m/s: R = 0.0625) and height (0.75 m: R = 0.25).
    ctx, _ = _eval_combiner(system, plant, model, sk, 0.4, 0.75)
    expected = _square_law_between_04_and_075(shifts)
    angles = system.GetOutputPort("reference_angles").Eval(ctx)
    assert angles[root_pitch] == pytest.approx(base + expected, abs=1e-12)
    assert system.GetOutputPort("swing_foot_reference").Eval(ctx)[0] == pytest.approx(base_h + expected, abs=1e-12)
    # Clamped outside the grid: the nearest corner exactly.
    ctx, _ = _eval_combiner(system, plant, model, sk, 1.5, 2.0)
    assert system.GetOutputPort("reference_angles").Eval(ctx)[root_pitch] == pytest.approx(base + shifts[(0.7, 1.0)], abs=1e-12)
    ctx, _ = _eval_combiner(system, plant, model, sk, 0.0, -1.0)
    assert system.GetOutputPort("reference_angles").Eval(ctx)[root_pitch] == pytest.approx(base + shifts[(0.3, 0.0)], abs=1e-12)


def test_combiner_weights_change_only_at_step_events(bip, combiner):
    plant, model, sk = bip
    system, _ = combiner
    ctx, _ = _eval_combiner(system, plant, model, sk, 0.3, 0.0)
    w0 = system.GetOutputPort("reference_weights").Eval(ctx).copy()
    system.GetInputPort("target").FixValue(ctx, np.array([0.7, 0.0, 0.1]))  # mid-step change: held
    np.testing.assert_array_equal(system.GetOutputPort("reference_weights").Eval(ctx), w0)
    system.GetInputPort("gait_phase").FixValue(ctx, np.array([1.0, 0.0, 4.0, 1.0]))  # step event: new weights
    w1 = system.GetOutputPort("reference_weights").Eval(ctx)
    assert w1[3] == pytest.approx(1.0) and w0[0] == pytest.approx(1.0)


def test_combiner_blends_a_thick_liquid_at_the_water_height_of_the_same_drag(bip, standard, combiner):
    """The weights of (V, H) in a liquid of rho mu are those of (V, H0 + (H - H0) (rho mu / 1000)^p) in water, above H0."""
    plant, model, sk = bip
    system, shifts = combiner
    grid = system.grid
    thick = BlendedReferenceSystem(plant, model, CompiledReference(standard), grid, drag_height_exponent=1.0, drag_height_base=0.25)
    half = BlendedReferenceSystem(plant, model, CompiledReference(standard), grid, drag_height_exponent=0.5, drag_height_base=0.25)

    def weights(block, height, liquid):
        ctx, _ = _eval_combiner(block, plant, model, sk, 0.4, height, liquid=liquid)
        return block.GetOutputPort("reference_weights").Eval(ctx)

    def water(height):
        return grid_weights(0.4, height, grid.speeds, grid.heights).ravel()

    # 0.45 m of a liquid 1.25 x as dense, 2 x as viscous: 0.2 m above H0 drags as 0.5 m of water (p = 1).
    liquid = np.array([0.45, 1250.0, 2.0])
    np.testing.assert_allclose(weights(thick, 0.45, liquid), water(0.75), atol=1e-12)
    np.testing.assert_allclose(weights(half, 0.45, liquid), water(0.25 + 0.2 * math.sqrt(2.5)), atol=1e-12)
    # Below H0, in water, without the liquid's state or with p = 0: the paper's weights at the height itself.
    np.testing.assert_allclose(weights(thick, 0.2, np.array([0.2, 1250.0, 2.0])), water(0.2), atol=1e-12)
    np.testing.assert_allclose(weights(thick, 0.45, np.array([0.45, 1000.0, 1.0])), water(0.45), atol=1e-12)
    np.testing.assert_allclose(weights(thick, 0.45, None), water(0.45), atol=1e-12)
    np.testing.assert_allclose(weights(system, 0.45, liquid), water(0.45), atol=1e-12)
    # The blended swing height follows: the square law at 0.75 m (R_h = 0.25) over the shifted variants.
    ctx, _ = _eval_combiner(thick, plant, model, sk, 0.4, 0.45, liquid=liquid)
    expected = _square_law_between_04_and_075(shifts)
    base_h = catmull_rom(standard.swing_foot.height, 0.4)
    assert thick.GetOutputPort("swing_foot_reference").Eval(ctx)[0] == pytest.approx(base_h + expected, abs=1e-12)


def test_variants_must_keep_the_standard_structure_and_cover_the_grid(standard, tmp_path):
    import copy

    bad = _variant(standard, 0.3, 0.0, 0.0)
    bad.trajectories[0].components = bad.trajectories[0].components[:1]
    merged = merge_variant(standard, bad, "bad.yaml")
    with pytest.raises(ConfigError, match="components per role differ"):
        check_same_structure(CompiledReference(standard), CompiledReference(merged), "bad.yaml")
    files = [_write(tmp_path, _variant(standard, 0.3, 0.0, 0.0)), _write(tmp_path, _variant(standard, 0.7, 0.5, 0.0))]
    with pytest.raises(ConfigError, match="no reference variant for speed"):
        load_grid(standard, files, "grid")
    good = copy.deepcopy(standard)
    assert merge_variant(good, ReferenceVariant(), "empty.yaml").trajectories == standard.trajectories


def test_the_shipped_reference_grid_is_complete(standard):
    from hydrowalk.control.reference_set import find_variant_files

    files = find_variant_files("walk_v*_h*", ROOT / "controllers")
    grid = load_grid(standard, files, "controllers")
    np.testing.assert_allclose(grid.speeds, [0.3, 0.7])
    np.testing.assert_allclose(grid.heights, [0.0, 0.25, 0.5, 0.75, 1.0])


# --- ImmersedIpm ------------------------------------------------------------------------


def _ipm_inputs(plant, model, sk, vz, vx=0.6):
    layout = SensorLayout(sk.n_bodies)
    sv = layout.unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(700.0, 0.0)))
    sv.com_velocity[:] = [vx, 0.0, vz]
    return layout.pack(sv)


def test_immersed_ipm_switches_to_the_ipm_exactly_when_the_com_starts_to_fall(bip, standard):
    plant, model, sk = bip
    system = ImmersedIpmSystem(
        plant,
        model,
        ImmersedIpm(alpha=0.1, rising_velocity="target", handover=0.0, sagittal_limits=[-1, 1], coronal_limits=[-1, 1]),
        CompiledReference(standard),
    )
    ctx = system.CreateDefaultContext()
    target = np.array([0.4, 0.0, 0.1])
    system.GetInputPort("target").FixValue(ctx, target)
    system.GetInputPort("gait_phase").FixValue(ctx, np.array([0.0, 0.3, 1.0, 0.0]))
    layout = SensorLayout(sk.n_bodies)
    for vz, falling in ((+0.05, False), (0.0, False), (-1e-6, True)):
        sensors = _ipm_inputs(plant, model, sk, vz, vx=0.9)
        system.GetInputPort("sensors").FixValue(ctx, sensors)
        state = system.GetOutputPort("foot_placement_state").Eval(ctx)
        assert bool(state[0]) == falling, vz
        sv = layout.unpack(sensors)
        P_user = system.placement(sv, 0, target, sv.com, sv.com_velocity, np.zeros(2), use_ipm=False)
        P_ipm = system.placement(sv, 0, target, sv.com, sv.com_velocity, np.zeros(2), use_ipm=True)
        # Closed forms: the user's target uses V_d, the IPM the measured velocity.
        h = sv.com[2] - sv.p[sk.b("l_foot")][2]
        assert P_user[0] - sv.com[0] == pytest.approx(ipm_step(np.array([0.4]), h)[0] - 0.1 * 0.4, abs=1e-12)
        assert P_ipm[0] - sv.com[0] == pytest.approx(ipm_step(np.array([0.9]), h)[0] - 0.1 * 0.4, abs=1e-12)
        out, used = system.evaluate(sensors, np.array([0.0, 1.0, 1.0, 0.0]), target, ctx.get_discrete_state(0).get_value(), False, None)
        assert used == falling
        np.testing.assert_allclose(out[:2], (P_ipm if falling else P_user)[:2], atol=1e-12)  # s(1) = 1
    # The falling phase latches for the rest of the step, and a recovery step uses the IPM all step.
    x = system.next_state(
        ctx.get_discrete_state(0).get_value(), _ipm_inputs(plant, model, sk, -0.1), np.array([0.0, 0.3, 1.0, 0.0]), target
    )
    x = system.next_state(x, _ipm_inputs(plant, model, sk, -0.1), np.array([0.0, 0.31, 1.0, 0.0]), target)
    assert x[6] == 1.0
    _, used = system.evaluate(_ipm_inputs(plant, model, sk, +0.3), np.array([0.0, 0.4, 1.0, 0.0]), target, x, False, None)
    assert used
    x = system.next_state(x, _ipm_inputs(plant, model, sk, +0.3), np.array([1.0, 0.0, 2.0, 1.0]), target)
    assert x[6] == 0.0
    _, used = system.evaluate(_ipm_inputs(plant, model, sk, +0.3), np.array([1.0, 0.1, 2.0, 0.0]), target, x, False, None)
    assert not used
    _, used = system.evaluate(_ipm_inputs(plant, model, sk, +0.3), np.array([1.0, 0.1, 2.0, 0.0]), target, x, True, None)
    assert used


def test_immersed_ipm_offset_update_follows_the_paper_and_is_bounded(bip, standard):
    plant, model, sk = bip
    beta, bound = 0.1, 0.09
    system = ImmersedIpmSystem(plant, model, ImmersedIpm(beta=beta, max_offset=bound), CompiledReference(standard))
    target = np.array([0.6, 0.0, 0.1])
    x = system.next_state(
        np.zeros(system.CreateDefaultContext().get_discrete_state_vector().size()),
        _ipm_inputs(plant, model, sk, 0.0, vx=0.8),
        np.array([0.0, 0.2, 0.0, 0.0]),
        target,
    )  # first tick: init
    delta = np.zeros(2)
    for step in range(1, 12):
        for phi in (0.1, 0.3, 0.5):  # a step at a constant 0.8 m/s
            x = system.next_state(x, _ipm_inputs(plant, model, sk, 0.0, vx=0.8), np.array([step % 2 == 0, phi, step - 1, 0.0]), target)
        x = system.next_state(x, _ipm_inputs(plant, model, sk, 0.0, vx=0.8), np.array([step % 2, 0.0, step, 1.0]), target)
        delta = np.minimum(delta + beta * (np.array([0.8, 0.0]) - target[:2]), bound)
        np.testing.assert_allclose(x[4:6], delta, atol=1e-12)
    assert x[4] == pytest.approx(bound)  # 11 steps x 0.02 m would be 0.22 m: bounded at 0.09


# --- ForceFieldCompensator ---------------------------------------------------------------


@pytest.mark.parametrize("stance", [0, 1])
def test_compensator_matches_inverse_dynamics_with_buoyancy_on_the_chains_it_controls(bip, stance):
    """Static pose under water: the torques a joint must supply to hold its subtree against weight
    and buoyancy (inverse dynamics, zero velocity and acceleration, the buoyancy applied as
    external forces at the centres of buoyancy) equal the compensator's on every joint outside
    the stance leg (chains ending at the pelvis)."""
    from pydrake.multibody.math import SpatialVelocity

    from hydrowalk.liquid.liquid_forces import LiquidForces, LiquidForcesSystem
    from hydrowalk.liquid.medium import Liquid

    plant, model, sk = bip
    ctx = posed(plant, model)
    q = plant.GetPositions(ctx)
    q[6] = 0.55  # pelvis low in 0.9 m of water: legs and part of the trunk immersed
    plant.SetPositions(ctx, q)
    volumes = {model.bodies[b.name]: b.volume for b in model.spec.bodies}
    liquid = LiquidForcesSystem(plant, volumes, Liquid(height=0.9, density=1000.0), LiquidForces())
    lctx = liquid.CreateDefaultContext()
    liquid.GetInputPort("body_poses").FixValue(
        lctx, [plant.EvalBodyPoseInWorld(ctx, plant.get_body(BodyIndex(i))) for i in range(plant.num_bodies())]
    )
    liquid.GetInputPort("body_spatial_velocities").FixValue(lctx, [SpatialVelocity(np.zeros(6)) for _ in range(plant.num_bodies())])
    buoyancy = liquid.GetOutputPort("buoyancy_force").Eval(lctx).reshape(-1, 3)
    center = liquid.GetOutputPort("buoyancy_center").Eval(lctx).reshape(-1, 3)
    assert buoyancy[:, 2].sum() > 100.0  # a real share of the weight
    # Inverse dynamics with gravity and the buoyancy forces applied.
    forces = MultibodyForces(plant)
    forces.mutable_generalized_forces()[:] = plant.CalcGravityGeneralizedForces(ctx)
    for k, name in enumerate(sk.body_names):
        body = model.bodies[name]
        X = plant.EvalBodyPoseInWorld(ctx, body)
        body.AddInForce(ctx, center[k] - X.translation(), SpatialForce(np.zeros(3), buoyancy[k]), plant.world_frame(), forces)
    tau_id = plant.CalcInverseDynamics(ctx, np.zeros(plant.num_velocities()), forces)[6:]
    sv = SensorLayout(sk.n_bodies).unpack(sensors_from_plant(plant, ctx, sk))
    system = ForceFieldCompensatorSystem(plant, model, ForceFieldCompensator(stance_chain="none"))
    gen = sk.torque_to_generalized(sv.R, system.joint_torques(sv.R, sv.p, stance, buoyancy, center))
    leg = sk.subtree[sk.j(("l_hip", "r_hip")[stance])]
    outside = np.array([not leg[sk.child[j]] for j in sk.dof_joint])
    np.testing.assert_allclose(gen[outside], tau_id[outside], atol=1e-8)
    # Dry (no buoyancy inputs) it is the gravity compensator.
    from hydrowalk.control.gravity_compensator import GravityCompensator, GravityCompensatorSystem

    gc = GravityCompensatorSystem(plant, model, GravityCompensator(stance_chain="hip"))
    ff = ForceFieldCompensatorSystem(plant, model, ForceFieldCompensator(stance_chain="hip"))
    np.testing.assert_allclose(ff.joint_torques(sv.R, sv.p, stance), gc.joint_torques(sv.R, sv.p, stance), atol=1e-12)


def test_compensator_system_reads_the_liquid_ports(bip):
    plant, model, sk = bip
    system = ForceFieldCompensatorSystem(plant, model, ForceFieldCompensator())
    ctx = system.CreateDefaultContext()
    pctx = posed(plant, model)
    sensors = sensors_from_plant(plant, pctx, sk)
    system.GetInputPort("sensors").FixValue(ctx, sensors)
    system.GetInputPort("gait_phase").FixValue(ctx, np.array([0.0, 0.3, 0.0, 0.0]))
    dry = system.GetOutputPort("compensation_torque").Eval(ctx).copy()
    sv = SensorLayout(sk.n_bodies).unpack(sensors)
    B = np.zeros((sk.n_bodies, 3))
    B[:, 2] = sk.masses * GRAVITY  # neutral buoyancy at the COMs: nothing left to compensate
    system.GetInputPort("buoyancy_force").FixValue(ctx, B.ravel())
    system.GetInputPort("buoyancy_center").FixValue(ctx, sv.p.ravel())
    wet = system.GetOutputPort("compensation_torque").Eval(ctx)
    assert np.abs(dry).max() > 10.0
    np.testing.assert_allclose(wet, 0.0, atol=1e-9)


# --- LearnedVelocityTuner ---------------------------------------------------------------


def test_eq1_converges_to_a_fixed_observed_curve_without_oscillation():
    rng = np.random.default_rng(0)
    observed = 0.6 + 0.15 * np.sin(np.linspace(0, np.pi, 11)) + 0.02 * rng.normal(size=11)
    curve = np.full(11, 0.6)
    seen = np.ones(11, bool)
    errors = []
    for _ in range(60):
        before = observed - curve
        curve, delta = learn_step(curve, observed, seen)
        after = observed - curve
        # Every key point moves toward the observation by at most Delta_avg and never overshoots.
        assert np.all(np.abs(after) <= np.abs(before) + 1e-15)
        assert np.all(np.sign(after) * np.sign(before) >= 0)
        assert np.all(np.abs(after - before) <= delta + 1e-15)
        errors.append(np.abs(after).max())
    # Monotone (no oscillation); the largest error shrinks geometrically as Delta_avg does.
    assert np.all(np.diff(errors) <= 1e-15) and errors[-1] < 1e-3 * 0.6
    # Unobserved key points keep their value.
    curve2, _ = learn_step(np.zeros(11), np.ones(11), np.arange(11) < 5)
    np.testing.assert_array_equal(curve2[5:], 0.0)


def test_uniform_catmull_rom_matches_the_reference_spline():
    values = np.array([0.1, 0.5, 0.2, 0.9, 0.4, 0.6, 0.3, 0.8, 0.7, 0.2, 0.5])
    knots = np.column_stack([np.linspace(0, 1, 11), values])
    for phi in (0.0, 0.03, 0.25, 0.5, 0.77, 1.0):
        assert catmull_rom_uniform(values, phi)[0] == pytest.approx(catmull_rom(knots, phi), abs=1e-12)


def _tuner_step(system, x, sensors, stance, target, k=11):
    for phi in np.linspace(0.0, 1.0, k):
        x = system.next_state(x, sensors, np.array([stance, phi, 0.0, 0.0]), target)
    return system.next_state(x, sensors, np.array([1 - stance, 0.0, 1.0, 1.0]), target)


def test_tuner_offsets_evolve_per_axis_and_recovery_triggers_then_resets(bip):
    plant, model, sk = bip
    # The paper's literal form: the sagittal curve holds absolute speeds and eq. (1) moves it towards them.
    cfg = LearnedVelocityTuner(
        recovery_threshold=0.1, coronal_recovery_threshold=0.1, max_sagittal=1e4, max_coronal=1e4, sagittal_relative_to_target=False,
        sagittal_curve_shape_only=False,
    )  # fmt: skip
    system = LearnedVelocityTunerSystem(plant, model, cfg)
    S = system.state_layout
    layout = SensorLayout(sk.n_bodies)
    sv = layout.unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(700.0, 0.0)))
    target = np.array([0.6, 0.1, 0.1])
    # Observed 0.55 forward and 0.05 sideways, constant: Delta_avg 0.05 (below the threshold).
    sv.com_velocity[:] = [0.55, 0.05, 0.0]
    sensors = layout.pack(sv)
    x = np.zeros(S.size)
    x = system.next_state(x, sensors, np.array([0.0, 0.0, 0.0, 0.0]), target)  # init: curves = target
    np.testing.assert_allclose(x[S.curves][:11], 0.6)
    x = _tuner_step(system, x, sensors, 0, target)
    np.testing.assert_allclose(x[S.offset], [(0.6 - 0.55) * 1.0, (0.1 - 0.05) * 0.2], atol=1e-12)
    assert x[S.recovery] == 0.0
    np.testing.assert_allclose(x[S.curves][:11], 0.55, atol=1e-12)  # moved all the way (|diff| = Delta_avg)
    # A step far from the learned curve (Delta_avg 0.4 > 0.1): recovery, the curve is kept.
    sv.com_velocity[:] = [0.15, 0.05, 0.0]
    fast = layout.pack(sv)
    curves = x[S.curves].copy()
    recoveries = []
    for _ in range(6):
        x = _tuner_step(system, x, fast, 0, target)
        recoveries.append(x[S.recovery])
        if len(recoveries) < 6:
            np.testing.assert_array_equal(x[S.curves], curves)
    # Five recovery steps, then the sixth resets the curves to the constant target and learns again.
    assert recoveries == [1.0] * 5 + [0.0]
    np.testing.assert_allclose(x[S.curves][:11], 0.6)
    np.testing.assert_allclose(x[S.offset], 0.0)
    # Drake ports: the recovery flag and the curves come from the state.
    ctx = system.CreateDefaultContext()
    ctx.SetDiscreteState(0, x)
    assert system.GetOutputPort("recovery").Eval(ctx)[0] == 0.0
    assert system.GetOutputPort("learned_velocity_curves").size() == 2 * 11 + 4


def test_tuner_compares_each_tick_with_its_own_target_on_a_ramp(bip):
    """A walk that follows a ramping target exactly learns nothing: K_off stays 0 and the relative
    curve stays 0 (against the step-end target the ramp would read as a 0.25 m/s lag); a walk
    0.02 m/s behind the ramp moves K_off by exactly 0.02 K_evo, and the curve only without
    ``sagittal_curve_shape_only`` (a constant lag is a mean error, not a shape)."""
    plant, model, sk = bip
    layout = SensorLayout(sk.n_bodies)
    sv = layout.unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(700.0, 0.0)))
    for lag, expected, shape_only in ((0.0, 0.0, True), (0.02, 0.02 * 1.0, True), (0.02, 0.02 * 1.0, False)):
        config = LearnedVelocityTuner(max_sagittal=1e4, max_coronal=1e4, sagittal_curve_shape_only=shape_only)
        system = LearnedVelocityTunerSystem(plant, model, config)
        S = system.state_layout
        ramp = 0.3 + 0.025 * np.arange(11)
        x = np.zeros(S.size)  # the first tick initialises: curves 0 (relative), K_off 0
        for i, phi in enumerate(np.linspace(0.0, 1.0, 11)):
            sv.com_velocity[:] = [ramp[i] - lag, 0.0, 0.0]
            x = system.next_state(x, layout.pack(sv), np.array([0.0, phi, 0.0, 0.0]), np.array([ramp[i], 0.0, 0.1]))
        x = system.next_state(x, layout.pack(sv), np.array([1.0, 0.0, 1.0, 1.0]), np.array([ramp[-1], 0.0, 0.1]))
        assert x[S.offset][0] == pytest.approx(expected, abs=1e-12)
        # Without the shape rule eq. (1) moves all the way to the lag (|diff| = Delta_avg).
        np.testing.assert_allclose(x[S.curves][:11], 0.0 if shape_only else -lag, atol=1e-12)
        assert x[S.recovery] == 0.0


def test_slow_steps_after_a_target_drop_wind_the_curve_down_only_without_the_shape_rule(bip):
    """Steps 0.15 m/s below the target with K_off at its force bound (as after a drop from 0.6 to
    0.3 m/s): the shape-only curve keeps mean 0 and its shape, so the target velocity stays at
    V_d + bound; the curve that learns the mean error falls by up to Delta_avg a step towards -0.15."""
    plant, model, sk = bip
    layout = SensorLayout(sk.n_bodies)
    sv = layout.unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(700.0, 0.0)))
    target = np.array([0.3, 0.0, 0.1])
    phis = np.linspace(0.0, 1.0, 11)
    shape = 0.03 * np.cos(2 * np.pi * phis)
    means = {}
    for shape_only in (True, False):
        system = LearnedVelocityTunerSystem(plant, model, LearnedVelocityTuner(sagittal_curve_shape_only=shape_only))
        S = system.state_layout
        bound = system._offset_bound[0]
        sv.com_velocity[:] = [0.15 + shape[0], 0.0, 0.0]
        x = system.next_state(np.zeros(S.size), layout.pack(sv), np.array([0.0, 0.0, 0.0, 0.0]), target)
        for step in range(4):
            for phi, dv in zip(phis, shape, strict=True):
                sv.com_velocity[:] = [0.15 + dv, 0.0, 0.0]
                x = system.next_state(x, layout.pack(sv), np.array([step % 2, phi, 0.0, 0.0]), target)
            sv.com_velocity[:] = [0.15 + shape[0], 0.0, 0.0]
            x = system.next_state(x, layout.pack(sv), np.array([1 - step % 2, 0.0, 1.0, 1.0]), target)
            assert x[S.recovery] == 0.0
        assert x[S.offset][0] == pytest.approx(bound, abs=1e-12)  # 0.15 a step, bounded
        curve = x[S.curves][:11]
        means[shape_only] = curve.mean()
        if shape_only:
            assert abs(curve.mean()) < 1e-12
            np.testing.assert_allclose(curve, shape - shape.mean(), atol=5e-3)  # the shape, within 1/6 of its amplitude after 4 steps
            aimed = system._target_velocity(x, 0.25, target, 0)[0]
            np.testing.assert_allclose(aimed, 0.3 + bound + np.interp(0.25, phis, curve), atol=5e-3)
    assert means[False] < -0.1  # 4 steps of at most Delta_avg each towards the mean error -0.15


def test_mass_weighted_jacobian_against_finite_differences(bip):
    """Generalized forces of the tuner = d(chain's mass-weighted COM)/dq . F with the stance foot fixed."""
    plant, model, sk = bip
    cfg = LearnedVelocityTuner(max_ankle_roll=1e9, max_ankle_pitch=1e9, min_heel_share=0.0, toe_force=0.0, back_reaction_at_hip=False)
    system = LearnedVelocityTunerSystem(plant, model, cfg)
    ctx = posed(plant, model)
    rng = np.random.default_rng(1)
    q0 = plant.GetPositions(ctx).copy()
    q0[7:] += rng.normal(0, 0.1, len(q0) - 7)
    plant.SetPositions(ctx, q0)
    stance = 0
    sv = SensorLayout(sk.n_bodies).unpack(
        sensors_from_plant(plant, ctx, sk, foot_force=(700.0, 0.0), heel_toe_force=(350.0, 350.0, 0.0, 0.0))
    )
    sv.w[:] = 0.0
    F = np.array([23.0, -11.0, 4.0])
    gen = sk.torque_to_generalized(sv.R, system.joint_torques(sv, np.array([stance, 0.5, 0, 0]), F))
    foot = model.bodies["l_foot"]
    M = system._M
    chain1 = ["l_lower_leg", "l_upper_leg", "pelvis"]

    def chain_point(names):
        X_WF = plant.EvalBodyPoseInWorld(ctx, foot)
        c = sum(sk.masses[sk.b(n)] * (X_WF.inverse() @ plant.EvalBodyPoseInWorld(ctx, model.bodies[n]).translation()) for n in names)
        return c / M, X_WF.rotation().matrix()

    eps = 1e-6
    for joint, names in (("l_ankle", chain1), ("l_knee", chain1), ("l_hip", chain1), ("pelvis_torso", ["torso"])):
        for k in range(model.velocity_slice(joint).start, model.velocity_slice(joint).stop):
            v = np.zeros(plant.num_velocities())
            v[k] = 1.0
            plant.SetPositions(ctx, q0)
            _, R_WF = chain_point(names)
            qdot = plant.MapVelocityToQDot(ctx, v)
            plant.SetPositions(ctx, q0 + eps * qdot)
            c1, _ = chain_point(names)
            plant.SetPositions(ctx, q0 - eps * qdot)
            cm, _ = chain_point(names)
            dc = (c1 - cm) / (2 * eps)  # velocity of the chain point relative to the foot, foot frame
            assert gen[k - 6] == pytest.approx(dc @ (R_WF.T @ F), abs=1e-6), (joint, k)
    plant.SetPositions(ctx, q0)
    # Joints outside the two chains get nothing.
    chains = {sk.j(n) for n in ("l_ankle", "l_knee", "l_hip", "pelvis_torso")}
    others = np.array([j not in chains for j in sk.dof_joint])
    np.testing.assert_allclose(gen[others], 0.0)


def test_bad_config_is_one_line(bip):
    from hydrowalk.control.learned_velocity_tuner import make_learned_velocity_tuner

    class Ctx:
        source, slot = "paper.yaml", "velocity_controller"

    with pytest.raises(ConfigError, match=r"paper.yaml: blocks.velocity_controller.key_points: 1; allowed"):
        make_learned_velocity_tuner(LearnedVelocityTuner(key_points=1), Ctx())
    with pytest.raises(ConfigError, match=r"paper.yaml: blocks.velocity_controller.coronal_lean: nan; allowed: a finite"):
        make_learned_velocity_tuner(LearnedVelocityTuner(coronal_lean=float("nan")), Ctx())
    from hydrowalk.control.force_field_compensator import make_force_field_compensator

    Ctx.slot = "compensator"
    with pytest.raises(ConfigError, match=r"paper.yaml: blocks.compensator.drag_stance_yaw: 1.5; allowed: 0 to 1$"):
        make_force_field_compensator(ForceFieldCompensator(drag_stance_yaw=1.5), Ctx())


def test_tuner_offset_stops_where_the_force_saturates(bip):
    plant, model, sk = bip
    cfg = LearnedVelocityTuner(kv_sagittal=30.0, max_sagittal=60.0, recovery_threshold=10.0, coronal_recovery_threshold=10.0)
    system = LearnedVelocityTunerSystem(plant, model, cfg)
    S = system.state_layout
    layout = SensorLayout(sk.n_bodies)
    sv = layout.unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(700.0, 0.0)))
    sv.com_velocity[:] = [0.2, 0.0, 0.0]
    sensors = layout.pack(sv)
    x = system.next_state(np.zeros(S.size), sensors, np.array([0.0, 0.0, 0.0, 0.0]), np.array([0.6, 0.0, 0.1]))
    for _ in range(5):
        x = _tuner_step(system, x, sensors, 0, np.array([0.6, 0.0, 0.1]))
    assert x[S.offset][0] == pytest.approx(60.0 / (30.0 * sk.total_mass))


def test_drag_compensation_option_matches_inverse_dynamics_with_the_drag_applied(bip):
    """drag_gain 1 (an extension; the paper ignores drag): the same J^T identity with arbitrary drag wrenches."""
    plant, model, sk = bip
    ctx = posed(plant, model)
    rng = np.random.default_rng(3)
    forces = MultibodyForces(plant)
    drag = rng.normal(0, 20, (sk.n_bodies, 3))
    points = np.zeros((sk.n_bodies, 3))
    sv = SensorLayout(sk.n_bodies).unpack(sensors_from_plant(plant, ctx, sk))
    pj = sk.joint_positions_world(sv.R, sv.p)
    torque_about_parent = np.zeros((sk.n_bodies, 3))
    for k, name in enumerate(sk.body_names):
        body = model.bodies[name]
        X = plant.EvalBodyPoseInWorld(ctx, body)
        points[k] = X.translation() + rng.normal(0, 0.05, 3)
        body.AddInForce(ctx, points[k] - X.translation(), SpatialForce(np.zeros(3), drag[k]), plant.world_frame(), forces)
        joints = np.flatnonzero(sk.child == k)
        origin = pj[joints[0]] if joints.size else sv.p[k]
        torque_about_parent[k] = np.cross(points[k] - origin, drag[k])
    tau_id = plant.CalcInverseDynamics(ctx, np.zeros(plant.num_velocities()), forces)[6:]
    system = ForceFieldCompensatorSystem(
        plant, model, ForceFieldCompensator(stance_chain="none", gain=0.0, drag_gain=1.0, drag_bodies="all")
    )
    gen = sk.torque_to_generalized(sv.R, system.joint_torques(sv.R, sv.p, 0, None, None, drag, torque_about_parent))
    leg = sk.subtree[sk.j("l_hip")]
    outside = np.array([not leg[sk.child[j]] for j in sk.dof_joint])
    np.testing.assert_allclose(gen[outside], tau_id[outside], atol=1e-8)


def test_drag_baseline_compensates_only_the_drag_beyond_the_baseline_liquid(bip):
    """drag_baseline B: the share max(0, 1 - B / (rho mu)) of the measured drag, through the ports:
    water (rho mu = B) gives exactly the no-drag torques, 3x viscosity two thirds of the full-drag
    torques' drag part, and no liquid_state (or no baseline) the documented fallbacks."""
    plant, model, sk = bip
    ctx = posed(plant, model)
    rng = np.random.default_rng(5)
    nb = sk.n_bodies
    drag = rng.normal(0, 20, (nb, 3))
    drag_torque = rng.normal(0, 5, (nb, 3))
    cfg = ForceFieldCompensator(drag_gain=0.75, drag_baseline=1000.0)
    system = ForceFieldCompensatorSystem(plant, model, cfg)
    assert system.drag_share(None) == 0.0
    assert system.drag_share(np.array([0.5, 1000.0, 1.0])) == 0.0
    assert system.drag_share(np.array([0.5, 1000.0, 3.0])) == pytest.approx(2.0 / 3.0)
    assert system.drag_share(np.array([0.5, 1500.0, 3.0])) == pytest.approx(1.0 - 1.0 / 4.5)
    assert system.drag_share(np.array([0.0, 0.0, 1.0])) == 0.0  # dry: nothing to compensate
    assert ForceFieldCompensatorSystem(plant, model, ForceFieldCompensator(drag_gain=0.75)).drag_share(None) == 1.0
    assert ForceFieldCompensatorSystem(plant, model, ForceFieldCompensator(drag_baseline=1000.0)).drag_share(np.array([0.5, 1e3, 3.0])) == 0.0

    def torque(block: ForceFieldCompensatorSystem, liquid_state: np.ndarray | None = None, with_drag: bool = True) -> np.ndarray:
        context = block.CreateDefaultContext()
        block.GetInputPort("sensors").FixValue(context, sensors_from_plant(plant, ctx, sk, foot_force=(700.0, 0.0)))
        block.GetInputPort("gait_phase").FixValue(context, np.array([0.0, 0.4, 0.0, 0.0]))
        if with_drag:
            block.GetInputPort("drag_force").FixValue(context, drag.ravel())
            block.GetInputPort("drag_torque_about_parent").FixValue(context, drag_torque.ravel())
        if liquid_state is not None:
            block.GetInputPort("liquid_state").FixValue(context, liquid_state)
        return block.GetOutputPort("compensation_torque").Eval(context)

    no_drag = torque(ForceFieldCompensatorSystem(plant, model, ForceFieldCompensator()), with_drag=False)
    np.testing.assert_array_equal(torque(system, np.array([0.5, 1000.0, 1.0])), no_drag)
    with_drag = torque(ForceFieldCompensatorSystem(plant, model, ForceFieldCompensator(drag_gain=0.75)))
    # linear in the drag: two thirds of the drag part at 3x viscosity
    np.testing.assert_allclose(torque(system, np.array([0.5, 1000.0, 3.0])) - no_drag, (with_drag - no_drag) * 2.0 / 3.0, atol=1e-9)
    assert np.abs(with_drag - no_drag).max() > 1.0  # the drag part is not trivially zero


@pytest.mark.parametrize("stance", [0, 1])
def test_drag_stance_yaw_removes_only_the_vertical_drag_torque_of_the_stance_hip(bip, stance):
    """drag_stance_yaw 0 (the default): the stance hip keeps its gravity-and-buoyancy torque about the vertical and
    the drag part of its horizontal torques; every other joint gets exactly the full compensation;
    values between scale the removed part linearly."""
    plant, model, sk = bip
    ctx = posed(plant, model)
    rng = np.random.default_rng(11)
    drag = rng.normal(0, 40, (sk.n_bodies, 3))
    drag_torque = rng.normal(0, 5, (sk.n_bodies, 3))
    sv = SensorLayout(sk.n_bodies).unpack(sensors_from_plant(plant, ctx, sk))

    def world(**kw) -> np.ndarray:
        block = ForceFieldCompensatorSystem(plant, model, ForceFieldCompensator(**kw))
        return block.joint_torques(sv.R, sv.p, stance, None, None, drag, drag_torque)

    no_drag = ForceFieldCompensatorSystem(plant, model, ForceFieldCompensator()).joint_torques(sv.R, sv.p, stance)
    full = world(drag_gain=1.0, drag_stance_yaw=1.0)
    cut = world(drag_gain=1.0)  # the default keeps none of it
    half = world(drag_gain=1.0, drag_stance_yaw=0.5)
    hip = sk.j(("l_hip", "r_hip")[stance])
    others = np.arange(sk.n_joints) != hip
    np.testing.assert_array_equal(cut[others], full[others])
    np.testing.assert_array_equal(cut[hip, :2], full[hip, :2])
    assert cut[hip, 2] == pytest.approx(no_drag[hip, 2], abs=1e-9)
    assert abs(full[hip, 2] - no_drag[hip, 2]) > 1.0  # the swing leg's drag has a yaw moment about the stance hip
    assert half[hip, 2] == pytest.approx(0.5 * (full[hip, 2] + no_drag[hip, 2]), abs=1e-9)


def test_tuner_learns_one_sway_curve_for_both_stances_while_walking_sideways(bip):
    """Walking sideways at the coronal target V_c, with the same mirror-symmetric sway in
    both stances: the coronal curve settles to the sway (relative to the target), no step is
    a recovery step, and the target velocity it commands is V_c plus the sway in world terms."""
    plant, model, sk = bip
    cfg = LearnedVelocityTuner(recovery_threshold=0.1, coronal_recovery_threshold=0.1, max_sagittal=1e4, max_coronal=1e4)
    system = LearnedVelocityTunerSystem(plant, model, cfg)
    S, k = system.state_layout, 11
    layout = SensorLayout(sk.n_bodies)
    sv = layout.unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(700.0, 700.0)))
    v_c = 0.15
    target = np.array([0.6, v_c, 0.1])
    phases = np.linspace(0.0, 1.0, k)
    sway = 0.08 * np.cos(np.pi * phases)  # in the stance-mirrored frame: + towards the stance side
    R = sv.R[system._pelvis]
    heading = np.arctan2(R[1, 0], R[0, 0])
    c, s = np.cos(heading), np.sin(heading)
    x = np.zeros(S.size)
    recoveries = []
    for step in range(12):
        stance = step % 2
        sign = 1.0 if stance == 0 else -1.0
        for phi, w in zip(phases, sway, strict=True):
            lateral = v_c + sign * w  # world-frame sideways COM velocity in the character frame
            sv.com_velocity[:] = [0.6 * c - lateral * s, 0.6 * s + lateral * c, 0.0]
            x = system.next_state(x, layout.pack(sv), np.array([stance, phi, 0.0, 0.0]), target)
        x = system.next_state(x, layout.pack(sv), np.array([1 - stance, 0.0, 1.0, 1.0]), target)
        recoveries.append(x[S.recovery])
    assert recoveries == [0.0] * 12
    np.testing.assert_allclose(x[S.curves][k:], sway, atol=0.02)
    for stance in (0, 1):
        sign = 1.0 if stance == 0 else -1.0
        # Mid-step the sway is 0: both stances command the sideways target itself.
        assert sign * system.target_velocity(x, 0.5, target, stance)[1] == pytest.approx(v_c, abs=0.02)


def _walk_coronal(system, sv, layout, target, lateral_of, steps, k=11):
    """Alternate stances for ``steps`` steps with world-frame sideways COM velocity lateral_of(stance, phi)."""
    S = system.state_layout
    R = sv.R[system._pelvis]
    heading = np.arctan2(R[1, 0], R[0, 0])
    c, s = np.cos(heading), np.sin(heading)
    def sensors(stance: int, phi: float) -> np.ndarray:
        lateral = lateral_of(stance, phi)
        sv.com_velocity[:] = [target[0] * c - lateral * s, target[0] * s + lateral * c, 0.0]
        return layout.pack(sv)

    # Every step gets the same k ticks: phi = 0 is the first tick (the step event's tick after the first step).
    phases = np.linspace(0.0, 1.0, k)
    x = system.next_state(np.zeros(S.size), sensors(0, 0.0), np.array([0, 0.0, 0.0, 0.0]), target)
    offsets = []
    for step in range(steps):
        stance = step % 2
        for phi in phases[1:]:
            x = system.next_state(x, sensors(stance, phi), np.array([stance, phi, 0.0, 0.0]), target)
        x = system.next_state(x, sensors(1 - stance, 0.0), np.array([1 - stance, 0.0, 1.0, 1.0]), target)
        offsets.append(x[S.offset][1])
    return x, np.array(offsets)


def test_tuner_coronal_offset_ignores_a_symmetric_sway_and_corrects_a_sideways_drift(bip):
    """A mirror-symmetric sway whose one-step mean in the mirrored frame is not 0 (the COM drifts
    towards the stance side, +0.03 m/s on average) walks straight: over each stride its world
    mean is the target, so K_off stays 0 (the per-step mirrored law winds it up: checked). A walk
    0.02 m/s short of a sideways target moves K_off by 0.02 K_evo a step from the second step,
    and both stances then command the extra 0.02 K_evo in the world frame."""
    plant, model, sk = bip
    layout = SensorLayout(sk.n_bodies)
    sv = layout.unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(700.0, 700.0)))
    sway = lambda stance, phi: (1.0 if stance == 0 else -1.0) * (0.03 + 0.08 * np.cos(np.pi * phi))  # noqa: E731
    big = dict(max_sagittal=1e4, max_coronal=1e4)
    stride = LearnedVelocityTunerSystem(plant, model, LearnedVelocityTuner(coronal_offset_per_stride=True, **big))
    _, offsets = _walk_coronal(stride, sv, layout, np.array([0.6, 0.0, 0.1]), sway, 12)
    np.testing.assert_allclose(offsets, 0.0, atol=1e-12)
    per_step = LearnedVelocityTunerSystem(plant, model, LearnedVelocityTuner(**big))  # the default law
    _, offsets = _walk_coronal(per_step, sv, layout, np.array([0.6, 0.0, 0.1]), sway, 12)
    np.testing.assert_allclose(offsets, -0.03 * 0.2 * np.arange(1, 13), atol=1e-9)
    v_c, lag = 0.1, 0.02
    target = np.array([0.6, v_c, 0.1])
    x, offsets = _walk_coronal(stride, sv, layout, target, lambda stance, phi: v_c - lag, 6)
    np.testing.assert_allclose(offsets, lag * 0.2 * np.arange(6), atol=1e-9)
    curves = x[stride.state_layout.curves].copy()
    for stance in (0, 1):
        sign = 1.0 if stance == 0 else -1.0
        x0 = x.copy()
        x0[stride.state_layout.curves] = 0.0  # the offset alone
        assert sign * stride.target_velocity(x0, 0.5, target, stance)[1] == pytest.approx(v_c + offsets[-1], abs=1e-12)
        fast = stride._target_velocity(x0, 0.5, target, stance)[1]
        assert fast == pytest.approx(stride.target_velocity(x0, 0.5, target, stance)[1], abs=1e-12)
    assert np.all(np.isfinite(curves))


def test_tuner_coronal_curve_bound_caps_a_learned_zigzag_and_leaves_the_rest_alone(bip):
    """A zigzag of 0.2 + 0.1 cos(pi phi) m/s towards the stance side (mirrored frame) is learned by
    eq. (1) to within 0.01 m/s of its key points when unbounded; with max_coronal_curve = 0.15
    every coronal key point ends at most 0.15 from the target, those the zigzag keeps below 0.15
    are learned as before, and the sagittal curve and K_off are the same numbers."""
    plant, model, sk = bip
    layout = SensorLayout(sk.n_bodies)
    sv = layout.unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(700.0, 700.0)))
    zigzag = lambda stance, phi: (1.0 if stance == 0 else -1.0) * (0.2 + 0.1 * np.cos(np.pi * phi))  # noqa: E731
    target = np.array([0.6, 0.0, 0.1])
    runs = {}
    for bound in (math.inf, 0.15):
        system = LearnedVelocityTunerSystem(plant, model, LearnedVelocityTuner(max_coronal_curve=bound, max_sagittal=1e4, max_coronal=1e4))
        x, offsets = _walk_coronal(system, sv, layout, target, zigzag, 30)
        S = system.state_layout
        assert x[S.recovery] == 0.0  # the last step was learned, not a recovery step
        runs[bound] = (x[S.curves].reshape(2, 11), offsets)
    observed = 0.2 + 0.1 * np.cos(np.pi * np.linspace(0.0, 1.0, 11))
    free, capped = runs[math.inf][0], runs[0.15][0]
    np.testing.assert_allclose(free[1], observed, atol=0.01)
    assert np.max(np.abs(capped[1])) <= 0.15 + 1e-12
    below = observed < 0.15
    assert below.any() and not below.all()
    np.testing.assert_allclose(capped[1][below], free[1][below], atol=1e-12)
    np.testing.assert_allclose(capped[1][~below], 0.15, atol=1e-12)
    np.testing.assert_array_equal(capped[0], free[0])
    np.testing.assert_array_equal(runs[0.15][1], runs[math.inf][1])


def test_tuner_coronal_position_term_aims_half_a_step_width_towards_the_swing_side(bip):
    """As !VirtualForce: the coronal force is kd (d_des - d) M, d_des mirrored per stance (swing side)."""
    from hydrowalk.control.skeleton import heading_of, yaw_matrix

    plant, model, sk = bip
    kd, share, width = 20.0, 1.0, 0.14
    cfg = LearnedVelocityTuner(kd_coronal=kd, kv_coronal=0.0, coronal_com_offset=share, max_coronal=1e6)
    system = LearnedVelocityTunerSystem(plant, model, cfg)
    x = np.zeros(system.state_layout.size)  # not yet valid: the constant target
    sv = SensorLayout(sk.n_bodies).unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(700.0, 700.0)))
    Rh = yaw_matrix(heading_of(sv.R[sk.root_body]))
    sv.com_velocity[:] = 0.0
    target = np.array([0.0, 0.0, width])
    for stance, foot, toward_swing in ((0, "l_foot", -1.0), (1, "r_foot", 1.0)):
        d_des = toward_swing * share * width / 2
        for d in (d_des, d_des + 0.04):
            sv.com[:] = sv.p[sk.b(foot)] + Rh @ np.array([0.0, d, 0.0])
            F = Rh.T @ system.force(sv, np.array([stance, 0.5, 0.0, 0.0]), target, x)
            assert F[1] == pytest.approx(kd * (d_des - d) * sk.total_mass, abs=1e-9)


def test_tuner_coronal_lean_pushes_towards_the_swing_side_in_either_stance(bip):
    """The lean is a mirrored target velocity: kv x lean x M towards the swing foot's side, nothing else changes."""
    from hydrowalk.control.skeleton import heading_of, yaw_matrix

    plant, model, sk = bip
    kv, lean = 9.0, 0.1
    forces = {}
    for value in (0.0, lean):
        cfg = LearnedVelocityTuner(kd_coronal=0.0, kv_coronal=kv, coronal_lean=value, max_coronal=1e6, max_sagittal=1e6)
        system = LearnedVelocityTunerSystem(plant, model, cfg)
        lay = system.state_layout
        x = np.zeros(lay.size)
        x[lay.valid] = 1.0  # learned curves and offsets all zero
        sv = SensorLayout(sk.n_bodies).unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(700.0, 700.0)))
        Rh = yaw_matrix(heading_of(sv.R[sk.root_body]))
        sv.com_velocity[:] = Rh @ np.array([0.6, 0.0, 0.0])
        target = np.array([0.6, 0.0, 0.1])
        for stance in (0, 1):
            forces[value, stance] = Rh.T @ system.force(sv, np.array([stance, 0.5, 0.0, 0.0]), target, x)
    for stance, toward_swing in ((0, -1.0), (1, 1.0)):
        assert forces[0.0, stance][:2] == pytest.approx([0.0, 0.0], abs=1e-9)
        assert forces[lean, stance][1] == pytest.approx(toward_swing * kv * lean * sk.total_mass, rel=1e-12)
        assert forces[lean, stance][0] == pytest.approx(0.0, abs=1e-9)


def test_relative_sagittal_curve_equals_the_absolute_one_at_a_constant_target_and_follows_a_new_one(bip):
    """sagittal_relative_to_target: the same target velocities while V_d is constant; a new V_d
    moves the whole target curve by the change at once (the absolute curve keeps its old values)."""
    plant, model, sk = bip
    layout = SensorLayout(sk.n_bodies)
    sv = layout.unpack(sensors_from_plant(plant, posed(plant, model), sk, foot_force=(700.0, 0.0)))
    systems = [
        LearnedVelocityTunerSystem(plant, model, LearnedVelocityTuner(sagittal_relative_to_target=rel, max_sagittal=1e4, max_coronal=1e4))
        for rel in (False, True)
    ]
    S = systems[0].state_layout
    target = np.array([0.7, 0.0, 0.1])
    speeds = [0.66, 0.71, 0.74, 0.69]
    states = [system.next_state(np.zeros(S.size), layout.pack(sv), np.array([0.0, 0.0, 0.0, 0.0]), target) for system in systems]
    for i, v in enumerate(speeds):
        sv.com_velocity[:] = [v, 0.02 * (-1) ** i, 0.0]
        states = [_tuner_step(system, x, layout.pack(sv), i % 2, target) for system, x in zip(systems, states, strict=True)]
    phases = np.linspace(0.0, 1.0, 7)
    a, r = ([np.array(system._target_velocity(x, p, target, 0)) for p in phases] for system, x in zip(systems, states, strict=True))
    np.testing.assert_allclose(a, r, atol=1e-12)
    slower = np.array([0.4, 0.0, 0.1])
    a2 = np.array([systems[0]._target_velocity(states[0], p, slower, 0) for p in phases])
    r2 = np.array([systems[1]._target_velocity(states[1], p, slower, 0) for p in phases])
    np.testing.assert_allclose(a2, a, atol=1e-12)
    np.testing.assert_allclose(r2[:, 0], np.array(r)[:, 0] - 0.3, atol=1e-12)
    np.testing.assert_allclose(r2, [systems[1].target_velocity(states[1], p, slower, 0) for p in phases], atol=1e-12)
