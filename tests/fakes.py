"""Fake blocks for tests: registered into a throwaway copy of the global registry."""

import dataclasses

import numpy as np
from pydrake.systems.framework import LeafSystem


@dataclasses.dataclass
class ExplodingTorque:
    """Test block: after ``start`` seconds, apply ``value`` to every joint (to make a run diverge)."""

    start: float = 0.05
    value: float = 1e9


class ExplodingTorqueSystem(LeafSystem):
    def __init__(self, nv: int, start: float, value: float) -> None:
        super().__init__()
        self._nv, self._start, self._value = nv, start, value
        self.DeclareVectorOutputPort("applied_generalized_force", nv, self._calc, prerequisites_of_calc={self.time_ticket()})

    def _calc(self, context, output) -> None:
        tau = np.zeros(self._nv)
        if context.get_time() >= self._start:
            tau[6:] = self._value
        output.SetFromVector(tau)


def register_fakes(monkeypatch) -> None:
    from hydrowalk.registry import REGISTRY

    REGISTRY.tags()
    monkeypatch.setattr(REGISTRY, "_types", dict(REGISTRY._types))
    REGISTRY.add(ExplodingTorque, lambda config, ctx: ExplodingTorqueSystem(ctx.plant.num_velocities(), config.start, config.value))
    REGISTRY.add(BuggyBlock, lambda config, ctx: BuggyBlockSystem(ctx.plant.num_velocities(), config.start))
    REGISTRY.add(ConstantGeneralizedForce, lambda config, ctx: ConstantGeneralizedForceSystem(ctx.plant.num_velocities(), config.value))


@dataclasses.dataclass
class NeedsInput:
    """Test block with an input nobody produces."""


class NeedsInputSystem(LeafSystem):
    def __init__(self) -> None:
        super().__init__()
        self.DeclareVectorInputPort("imaginary_signal", 1)


@dataclasses.dataclass
class BuggyBlock:
    """Test block whose output raises after ``start`` seconds (a bug in a block)."""

    start: float = 0.05


class BuggyBlockSystem(LeafSystem):
    def __init__(self, nv: int, start: float) -> None:
        super().__init__()
        self._nv, self._start = nv, start
        self.DeclareVectorOutputPort("applied_generalized_force", nv, self._calc, prerequisites_of_calc={self.time_ticket()})

    def _calc(self, context, output) -> None:
        if context.get_time() >= self._start:
            raise KeyError("no such joint 'l_kneee'")
        output.SetFromVector(np.zeros(self._nv))


@dataclasses.dataclass
class ConstantGeneralizedForce:
    """Test block: a constant generalized force ``value`` on every velocity [N or N m], as ``extra_generalized_force``."""

    value: float = 3.0


class ConstantGeneralizedForceSystem(LeafSystem):
    def __init__(self, nv: int, value: float) -> None:
        super().__init__()
        self.DeclareVectorOutputPort("extra_generalized_force", nv, lambda context, output: output.SetFromVector(np.full(nv, value)))
