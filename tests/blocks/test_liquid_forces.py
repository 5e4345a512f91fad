"""!LiquidForces alone on the Bip: Archimedes per body, nothing in the dry, drag against the motion
that scales with density, viscosity and speed squared, and the liquid's state as configured."""

import numpy as np
import pytest
from pydrake.common.value import AbstractValue

from hydrowalk.environment import Environment
from hydrowalk.liquid.liquid_forces import LiquidForces
from hydrowalk.liquid.medium import Liquid
from hydrowalk.model.poses import set_start_state
from tests.blocks.harness import build_alone

G = 9.81


def liquid_block(height: float, density: float = 1000.0, viscosity: float = 1.0):
    return build_alone(LiquidForces(element_size=0.04), env=Environment(name="test", liquid=Liquid(height=height, density=density, viscosity=viscosity)))


def evaluate(alone, velocity=(0.0, 0.0, 0.0)):
    plant, pc = alone.plant, alone.plant_context
    set_start_state(plant, pc, alone.model, "walking")
    v = np.zeros(plant.num_velocities())
    v[3:6] = velocity
    plant.SetVelocities(pc, v)
    ctx = alone.context()
    alone.system.GetInputPort("body_poses").FixValue(ctx, AbstractValue.Make(plant.get_body_poses_output_port().Eval(pc)))
    alone.system.GetInputPort("body_spatial_velocities").FixValue(
        ctx, AbstractValue.Make(plant.get_body_spatial_velocities_output_port().Eval(pc))
    )
    return ctx


def test_archimedes_per_body_and_nothing_on_dry_ground():
    deep = liquid_block(3.0)
    ctx = evaluate(deep)
    volume = deep.eval(ctx, "immersed_volume")
    buoyancy = deep.eval(ctx, "buoyancy_force").reshape(-1, 3)
    assert np.all(volume > 0)
    np.testing.assert_allclose(buoyancy[:, 2], 1000.0 * G * volume, rtol=1e-9)
    np.testing.assert_allclose(buoyancy[:, :2], 0.0, atol=1e-12)
    # Fully immersed (surface 3 m, head below 2 m): about the body's own density, a little under 1 t/m^3 x volume.
    mass = deep.plant.CalcTotalMass(deep.plant_context, [deep.model.instance])
    assert 0.8 < mass / volume.sum() / 1000.0 < 1.3
    assert deep.eval(ctx, "surface_height_at_root")[0] == pytest.approx(3.0)
    np.testing.assert_allclose(deep.eval(ctx, "liquid_state"), [3.0, 1000.0, 1.0])
    dry = liquid_block(0.0)
    ctx = evaluate(dry, velocity=(1.0, 0.0, 0.0))
    for port in ("immersed_volume", "buoyancy_force", "drag_force"):
        np.testing.assert_array_equal(dry.eval(ctx, port), 0.0)


def test_drag_opposes_the_motion_and_scales_with_rho_mu_and_v_squared():
    base = liquid_block(3.0)
    at_rest = base.eval(evaluate(base), "drag_force")
    np.testing.assert_allclose(at_rest, 0.0, atol=1e-12)
    u = np.array([0.5, 0.2, 0.0])
    drag = base.eval(evaluate(base, u), "drag_force").reshape(-1, 3).sum(axis=0)
    assert drag @ u < 0
    assert base.eval(evaluate(base, u), "drag_power")[0] == pytest.approx(drag @ u, rel=1e-9)
    faster = base.eval(evaluate(base, 2 * u), "drag_force").reshape(-1, 3).sum(axis=0)
    np.testing.assert_allclose(faster, 4 * drag, rtol=1e-9, atol=1e-9)
    thick = liquid_block(3.0, density=1500.0, viscosity=3.0)
    np.testing.assert_allclose(thick.eval(evaluate(thick, u), "drag_force").reshape(-1, 3).sum(axis=0), 4.5 * drag, rtol=1e-9, atol=1e-9)


def test_the_applied_wrench_is_buoyancy_at_its_centre_plus_drag():
    """The plant gets, per body, the buoyancy and the drag: in sum the same forces, and the same
    moment about the world origin as the buoyancy at its centres plus the drag at the parent joints
    with its torques about them."""
    from pydrake.multibody.tree import BodyIndex

    alone = liquid_block(0.8)
    u = np.array([0.4, 0.0, 0.1])
    ctx = evaluate(alone, u)
    plant, pc = alone.plant, alone.plant_context
    wrenches = alone.system.GetOutputPort("applied_spatial_force").Eval(ctx)
    buoyancy = alone.eval(ctx, "buoyancy_force").reshape(-1, 3)
    center = alone.eval(ctx, "buoyancy_center").reshape(-1, 3)
    drag = alone.eval(ctx, "drag_force").reshape(-1, 3)
    drag_torque = alone.eval(ctx, "drag_torque_about_parent").reshape(-1, 3)
    force, moment = np.zeros(3), np.zeros(3)
    for w in wrenches:
        X = plant.EvalBodyPoseInWorld(pc, plant.get_body(BodyIndex(int(w.body_index))))
        point = X @ w.p_BoBq_B
        force += w.F_Bq_W.translational()
        moment += w.F_Bq_W.rotational() + np.cross(point, w.F_Bq_W.translational())
    np.testing.assert_allclose(force, buoyancy.sum(axis=0) + drag.sum(axis=0), atol=1e-9)
    model = alone.model
    expected = np.cross(center, buoyancy).sum(axis=0)
    for i, name in enumerate(model.body_names()):
        body = model.bodies[name]
        joint = next((j for j in model.joints.values() if j.child_body().index() == body.index()), None)
        origin = plant.EvalBodyPoseInWorld(pc, body).translation() if joint is None else joint.frame_on_child().CalcPoseInWorld(pc).translation()
        expected += np.cross(origin, drag[i]) + drag_torque[i]
    np.testing.assert_allclose(moment, expected, atol=1e-8)
    assert alone.eval(ctx, "input_not_finite")[0] == 0.0


def _fix_plant_state(alone, ctx, velocity) -> None:
    plant, pc = alone.plant, alone.plant_context
    set_start_state(plant, pc, alone.model, "walking")
    v = np.zeros(plant.num_velocities())
    v[3:6] = velocity
    plant.SetVelocities(pc, v)
    alone.system.GetInputPort("body_poses").FixValue(ctx, AbstractValue.Make(plant.get_body_poses_output_port().Eval(pc)))
    alone.system.GetInputPort("body_spatial_velocities").FixValue(
        ctx, AbstractValue.Make(plant.get_body_spatial_velocities_output_port().Eval(pc))
    )


def _wrench_table(alone, ctx) -> np.ndarray:
    return np.array([[int(f.body_index), *f.F_Bq_W.get_coeffs()] for f in alone.system.GetOutputPort("applied_spatial_force").Eval(ctx)])


def test_a_held_liquid_keeps_its_sample_until_the_next_multiple_of_the_period():
    """update_period: the forces sampled at t = 0 are held at 0.5 ms although the body moved, and at 1 ms
    they are those of the block that evaluates at every step, for the body's motion then."""
    env = Environment(name="test", liquid=Liquid(height=0.8))
    held = build_alone(LiquidForces(element_size=0.04, update_period=1e-3), env=env)
    every_step = build_alone(LiquidForces(element_size=0.04), env=env)
    slow, fast = np.array([0.2, 0.0, 0.0]), np.array([0.9, 0.0, -0.3])
    ctx, reference = held.context(), every_step.context()
    _fix_plant_state(held, ctx, slow)
    _fix_plant_state(every_step, reference, slow)
    at_slow = _wrench_table(every_step, reference)
    np.testing.assert_array_equal(_wrench_table(held, ctx), at_slow)
    ctx.SetDiscreteState(held.system.EvalUniquePeriodicDiscreteUpdate(ctx).get_vector(0).get_value())
    ctx.SetTime(5e-4)
    _fix_plant_state(held, ctx, fast)
    np.testing.assert_array_equal(_wrench_table(held, ctx), at_slow)
    np.testing.assert_array_equal(held.eval(ctx, "drag_force"), every_step.eval(reference, "drag_force"))
    _fix_plant_state(every_step, reference, fast)
    at_fast = _wrench_table(every_step, reference)
    assert not np.allclose(at_fast[:, 1:], at_slow[:, 1:])
    ctx.SetTime(1e-3)
    np.testing.assert_array_equal(_wrench_table(held, ctx), at_fast)
    np.testing.assert_array_equal(held.eval(ctx, "drag_force"), every_step.eval(reference, "drag_force"))


def test_a_liquid_held_for_one_plant_step_walks_bit_for_bit_like_the_unheld_one():
    """With update_period equal to the plant's time step every step is a new sample: the same simulation."""
    from hydrowalk.runner import run_scenario
    from hydrowalk.scenario import load_scenario

    env = Environment(name="water_0.8", liquid=Liquid(height=0.8))
    runs = []
    for period in (0.0, 1e-3):
        scenario = load_scenario(
            "stand_in_water",
            ["duration: 0.1", "plant: {time_step: 0.001}", f"blocks: {{liquid: !LiquidForces {{update_period: {period}}}}}"],
        )
        runs.append(run_scenario(scenario, env, progress=False))
    unheld, held = runs
    assert held.metrics["status"] == "ok" and set(held.logs) == set(unheld.logs)
    for key, log in unheld.logs.items():
        np.testing.assert_array_equal(held.logs[key], log, err_msg=key)


def test_the_generalized_force_is_the_jacobian_transpose_of_the_applied_wrenches():
    """liquid_generalized_force = sum over the wrenches of J_b^T F_b, J_b the plant's spatial-velocity
    Jacobian of the body origin (Drake's), with the block reading the plant's lists or the vector."""
    from pydrake.multibody.tree import BodyIndex, JacobianWrtVariable

    from hydrowalk.body_kinematics import BodyKinematicsSystem

    alone = liquid_block(0.8)
    u = np.array([0.5, -0.2, 0.3])
    plant, pc = alone.plant, alone.plant_context
    ctx = alone.context()
    set_start_state(plant, pc, alone.model, "walking")
    v = np.random.default_rng(3).normal(0.0, 0.5, plant.num_velocities())
    v[3:6] = u
    plant.SetVelocities(pc, v)
    for name in ("body_poses", "body_spatial_velocities"):
        alone.system.GetInputPort(name).FixValue(ctx, AbstractValue.Make(getattr(plant, f"get_{name}_output_port")().Eval(pc)))
    expected = np.zeros(plant.num_velocities())
    wrenches = alone.system.GetOutputPort("applied_spatial_force").Eval(ctx)
    assert len(wrenches) > 5
    world = plant.world_frame()
    for w in wrenches:
        frame = plant.get_body(BodyIndex(int(w.body_index))).body_frame()
        J = plant.CalcJacobianSpatialVelocity(pc, JacobianWrtVariable.kV, frame, w.p_BoBq_B, world, world)
        expected += J.T @ w.F_Bq_W.get_coeffs()
    from_lists = alone.eval(ctx, "liquid_generalized_force")
    np.testing.assert_allclose(from_lists, expected, rtol=0, atol=1e-10 * np.abs(expected).max())
    kinematics = BodyKinematicsSystem(plant)
    kinematics_context = kinematics.CreateDefaultContext()
    kinematics.GetInputPort("state").FixValue(kinematics_context, plant.GetPositionsAndVelocities(pc))
    alone.system.GetInputPort("body_kinematics").FixValue(ctx, kinematics.get_output_port().Eval(kinematics_context))
    np.testing.assert_allclose(alone.eval(ctx, "liquid_generalized_force"), expected, rtol=0, atol=1e-10 * np.abs(expected).max())
    dry = liquid_block(0.0)
    np.testing.assert_array_equal(dry.eval(evaluate(dry, u), "liquid_generalized_force"), 0.0)
