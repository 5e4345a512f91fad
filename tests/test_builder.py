"""Wiring errors are one line (every shipped diagram is built and run in tests/test_smoke.py)."""

from pathlib import Path

import numpy as np
import pytest

from hydrowalk.builder import build_diagram
from hydrowalk.environment import Environment, load_environment
from hydrowalk.errors import ConfigError
from hydrowalk.model.poses import set_start_state
from hydrowalk.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]


def test_a_block_input_without_a_producer_is_a_one_line_error(tmp_path, monkeypatch):
    from tests.fakes import register_fakes

    register_fakes(monkeypatch)
    from hydrowalk.registry import REGISTRY
    from tests.fakes import NeedsInput, NeedsInputSystem

    REGISTRY.add(NeedsInput, lambda config, ctx: NeedsInputSystem())
    path = tmp_path / "d.yaml"
    path.write_text("blocks: {needy: !NeedsInput {}}\n")
    with pytest.raises(ConfigError) as info:
        build_diagram(load_scenario(path), Environment(name="dry"))
    message = str(info.value)
    assert "blocks.needy" in message and "'imaginary_signal'" in message and "state" in message


def test_two_producers_of_one_signal_are_refused(tmp_path):
    path = tmp_path / "d.yaml"
    path.write_text("blocks: {a: !StandingPd {}, b: !StandingPd {}}\n")
    with pytest.raises(ConfigError) as info:
        build_diagram(load_scenario(path), Environment(name="dry"))
    assert "applied_generalized_force" in str(info.value) and "blocks.b" in str(info.value)


def _assert_one_line_error_on_paper(overlay: str, key: str) -> None:
    """Loading or building paper.yaml with ``overlay`` fails with one line naming the file, ``key`` and the allowed values."""
    with pytest.raises(ConfigError) as info:
        build_diagram(load_scenario(ROOT / "diagrams" / "paper.yaml", [overlay]), Environment(name="dry"))
    message = str(info.value)
    assert "\n" not in message and "paper.yaml" in message and key in message and "allowed:" in message


@pytest.mark.parametrize(
    "field, value", [("grip_spin_rate", "-1.0"), ("yaw_grip_flat", ".nan"), ("gain_scale", "0.0"), ("stance_knee_full_weight_share", "0.0")]
)
def test_a_pd_field_out_of_range_is_one_line_naming_file_key_and_range(field, value):
    _assert_one_line_error_on_paper(f"blocks: {{pd: !PdTracking {{{field}: {value}}}}}", f"blocks.pd.{field}")


@pytest.mark.parametrize("value", ["0.0", "-0.1", ".nan"])
def test_a_tuner_coronal_curve_bound_out_of_range_is_one_line_naming_file_key_and_range(value):
    overlay = f"blocks: {{velocity_controller: !LearnedVelocityTuner {{max_coronal_curve: {value}}}}}"
    _assert_one_line_error_on_paper(overlay, "blocks.velocity_controller.max_coronal_curve")


def test_the_liquid_block_feeds_its_buoyancy_to_the_pd_which_keeps_its_gains_on_dry_ground():
    """!PdTracking reads buoyancy_force from !LiquidForces (the stance knee's weight share) in both
    shipped stacks; on dry ground that force is zero and the PD keeps the reference gains."""
    opt_in = ["blocks: {pd: !PdTracking {stance_knee_weight_exponent: 1.0}}"]
    for env_name, dry in (("water_0.75", False), ("dry", True)):
        env = load_environment(ROOT / "environments" / f"{env_name}.yaml")
        for name in ("paper", "coros2010"):
            default = build_diagram(load_scenario(name), env).blocks["pd"]
            assert default.stance_knee_gain(np.ones(3 * 15)) == 1.0  # the default is off
            built = build_diagram(load_scenario(name, opt_in), env)
            pd = built.blocks["pd"]
            root = built.diagram.CreateDefaultContext()
            plant_context = built.plant.GetMyMutableContextFromRoot(root)
            set_start_state(built.plant, plant_context, built.model, "walking")
            port = pd.GetInputPort("buoyancy_force")
            context = pd.GetMyContextFromRoot(root)
            assert port.HasValue(context), name
            gain = pd.stance_knee_gain(port.Eval(context))
            assert (gain == 1.0) if dry else (0.5 < gain < 0.95), (name, env_name, gain)


def test_blocks_share_one_skeleton_and_know_their_connected_inputs_as_drake_does():
    """One Skeleton per diagram; every block's ``has_input`` agrees with Drake's ``HasValue`` on every input."""
    from pydrake.systems.framework import InputPort

    scenario = load_scenario("paper", ["duration: 0.01"])
    built = build_diagram(scenario, load_environment(ROOT / "environments" / "water_0.5.yaml"))
    skeletons = {id(b.skeleton) for b in built.blocks.values() if hasattr(b, "skeleton")}
    assert len(skeletons) == 1 and len([b for b in built.blocks.values() if hasattr(b, "skeleton")]) >= 7
    context = built.diagram.CreateDefaultContext()
    asked = 0
    for system in [*built.blocks.values(), built.telemetry]:
        if not hasattr(system, "has_input"):
            continue
        sc = system.GetMyContextFromRoot(context)
        held = [v for v in vars(system).values() if isinstance(v, InputPort)]
        held += [p for v in vars(system).values() if isinstance(v, (list, dict)) for p in (v.values() if isinstance(v, dict) else v) if isinstance(p, InputPort)]
        for port in [*held, *(system.get_input_port(i) for i in range(system.num_input_ports()))]:
            assert system.has_input(port, sc) == port.HasValue(sc), f"{system.get_name()}.{port.get_name()}"
            asked += 1
    assert asked > 20
    # Connected optional inputs are answered without asking Drake: the tuner's recovery feeds the IPM.
    ipm = built.blocks["foot_placement"]
    assert id(ipm._recovery) in ipm._connected_input_ids
    assert id(built.blocks["torque_limiter"]._start_weight) not in built.blocks["torque_limiter"]._connected_input_ids


def test_the_plant_gets_the_torque_plus_the_liquid_and_the_logs_see_the_torque_alone():
    """With the liquid the plant's generalized-force input is the torque limiter's output plus the
    liquid's generalized force (its spatial-force input unconnected) and the telemetry's torque input
    is the limiter's; a diagram without the liquid wires its torque to the plant directly."""
    for name, torque_block, env in (
        ("paper", "torque_limiter", load_environment(ROOT / "environments" / "water_1.0.yaml")),
        ("standing", "controller", Environment(name="dry")),
    ):
        built = build_diagram(load_scenario(name, ["duration: 0.01"]), env)
        plant = built.plant
        context = built.diagram.CreateDefaultContext()
        plant_context = plant.GetMyMutableContextFromRoot(context)
        set_start_state(plant, plant_context, built.model, "walking")
        block = built.blocks[torque_block]
        torque = block.GetOutputPort("applied_generalized_force").Eval(block.GetMyContextFromRoot(context))
        applied = plant.get_applied_generalized_force_input_port().Eval(plant_context)
        logged = built.telemetry.GetInputPort("applied_generalized_force").Eval(built.telemetry.GetMyContextFromRoot(context))
        np.testing.assert_array_equal(logged, torque)
        assert not plant.get_applied_spatial_force_input_port().HasValue(plant_context)
        if "liquid" in built.blocks:
            liquid = built.blocks["liquid"]
            from_liquid = liquid.GetOutputPort("liquid_generalized_force").Eval(liquid.GetMyContextFromRoot(context))
            assert np.abs(from_liquid).max() > 10.0  # buoyancy on the floating base
            np.testing.assert_array_equal(applied, torque + from_liquid)
        else:
            assert name == "standing" and not built.diagram.HasSubsystemNamed("generalized_force_sum")
            np.testing.assert_array_equal(applied, torque)


def test_every_generalized_force_output_is_summed_into_the_plant_input(monkeypatch):
    """A further block output ending in ``_generalized_force`` joins the torque and the liquid's
    generalized force at the plant's input; alone with a torque, the two are summed."""
    from tests.fakes import register_fakes

    register_fakes(monkeypatch)
    for name, env, expected_terms in (
        ("paper", load_environment(ROOT / "environments" / "water_1.0.yaml"), 4),  # torque, liquid, joint limits, extra
        ("standing", Environment(name="dry"), 2),
    ):
        built = build_diagram(load_scenario(name, ["duration: 0.01", "blocks: {extra: !ConstantGeneralizedForce {value: 3.0}}"]), env)
        context = built.diagram.CreateDefaultContext()
        plant_context = built.plant.GetMyMutableContextFromRoot(context)
        set_start_state(built.plant, plant_context, built.model, "walking")
        terms = [
            system.GetOutputPort(port).Eval(system.GetMyContextFromRoot(context))
            for system in built.blocks.values()
            for port in (system.get_output_port(i).get_name() for i in range(system.num_output_ports()))
            if port.endswith("_generalized_force")
        ]
        assert len(terms) == expected_terms
        applied = built.plant.get_applied_generalized_force_input_port().Eval(plant_context)
        np.testing.assert_allclose(applied, np.sum(terms, axis=0), rtol=1e-14, atol=1e-12)
        assert any(np.array_equal(term, np.full(built.plant.num_velocities(), 3.0)) for term in terms)
