"""Block registry: built-ins register by tag; outside packages add blocks by entry point."""

import sys
import textwrap

import pytest

from hydrowalk.environment import Environment
from hydrowalk.errors import ConfigError
from hydrowalk.registry import ENTRY_POINT_GROUP, REGISTRY, Registry


def test_builtin_tags_are_config_class_names():
    for tag in REGISTRY.tags():
        assert REGISTRY.get(tag).config_type.__name__ == tag


def test_unknown_tag_lists_known_ones():
    with pytest.raises(ConfigError) as info:
        REGISTRY.get("NoSuchBlock")
    assert "!StandingPd" in str(info.value)


@pytest.fixture
def outside_package(tmp_path, monkeypatch):
    """A tiny installed distribution (dist-info on sys.path) with a hydrowalk.blocks entry point."""
    pkg = tmp_path / "hw_outside"
    pkg.mkdir()
    (pkg / "__init__.py").write_text(
        textwrap.dedent(
            '''
            import dataclasses
            import numpy as np
            from pydrake.systems.framework import LeafSystem

            @dataclasses.dataclass
            class ConstantTorque:
                """Apply the same generalized force every step (a test block)."""
                value: float = 0.0

            class ConstantTorqueSystem(LeafSystem):
                def __init__(self, nv, value):
                    super().__init__()
                    self._tau = np.full(nv, value)
                    self._tau[:6] = 0.0
                    self.DeclareVectorOutputPort("applied_generalized_force", nv,
                        lambda context, out: out.SetFromVector(self._tau), prerequisites_of_calc={self.nothing_ticket()})

            def register(registry):
                registry.add(ConstantTorque,
                    lambda config, ctx: ConstantTorqueSystem(ctx.plant.num_velocities(), config.value))
            '''
        )
    )
    dist = tmp_path / "hw_outside-0.1.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: hw-outside\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text(f"[{ENTRY_POINT_GROUP}]\nhw_outside = hw_outside:register\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    yield
    sys.modules.pop("hw_outside", None)


def test_entry_point_adds_a_block_without_editing_hydrowalk(outside_package, tmp_path, monkeypatch):
    assert "ConstantTorque" in Registry().tags()
    # The global registry, as the CLI uses it, discovers the entry point on (re)load.
    monkeypatch.setattr(REGISTRY, "_types", dict(REGISTRY._types))
    monkeypatch.setattr(REGISTRY, "_loaded", False)
    assert {"ConstantTorque", "StandingPd"} <= set(REGISTRY.tags())

    from hydrowalk.builder import build_diagram
    from hydrowalk.scenario import load_scenario

    path = tmp_path / "outside.yaml"
    path.write_text("duration: 0.1\nblocks: {torque: !ConstantTorque {value: 1.5}}\n")
    scenario = load_scenario(path)
    assert type(scenario.blocks["torque"]).__name__ == "ConstantTorque"
    built = build_diagram(scenario, Environment(name="dry"))
    assert "torque" in built.diagram.GetGraphvizString()
    ctx = built.diagram.CreateDefaultContext()
    tau = built.blocks["torque"].get_output_port().Eval(built.blocks["torque"].GetMyContextFromRoot(ctx))
    assert tau[6:].tolist() == [1.5] * 28
