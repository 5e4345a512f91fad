"""The one registry of block types.

A block type is a config dataclass (its class name is the YAML tag, as in
``controller: !StandingPd {kp_scale: 1.0}``) plus a factory that turns a config into
a Drake ``LeafSystem`` (or ``Diagram``). Blocks register with ``@register_block``;
outside packages add theirs through the entry-point group ``hydrowalk.blocks``
without editing hydrowalk::

    # pyproject.toml of the outside package
    [project.entry-points."hydrowalk.blocks"]
    my_blocks = "my_package.blocks:register"

where ``register(registry)`` calls ``registry.add(MyConfig, make_my_system)``, or
the entry point names a module whose import runs ``@register_block`` decorators.

Blocks never talk to each other except through ports. The diagram builder wires
every input port to the one output port of the same name (see
``hydrowalk.builder``); plant ports join that namespace as ``state``,
``body_poses``, ``body_spatial_velocities`` and ``contact_results``; block outputs
whose names end in ``_generalized_force`` are summed into the plant's generalized-force
input, and an output ``applied_spatial_force`` drives its spatial-force input.
"""

import dataclasses
import importlib
from collections.abc import Callable
from importlib.metadata import entry_points
from typing import Any

from hydrowalk.errors import ConfigError

ENTRY_POINT_GROUP = "hydrowalk.blocks"

_BUILTIN_MODULES = (
    "hydrowalk.control.standing_pd",
    "hydrowalk.control.sensors",
    "hydrowalk.control.gait_phase",
    "hydrowalk.control.pose_targets",
    "hydrowalk.control.pd_tracking",
    "hydrowalk.control.torque_limiter",
    "hydrowalk.control.gravity_compensator",
    "hydrowalk.control.linear_ipm",
    "hydrowalk.control.swing_ik",
    "hydrowalk.control.virtual_force",
    "hydrowalk.control.force_field_compensator",
    "hydrowalk.control.immersed_ipm",
    "hydrowalk.control.reference_combiner",
    "hydrowalk.control.single_reference",
    "hydrowalk.control.learned_velocity_tuner",
    "hydrowalk.control.weight_shift_start",
    "hydrowalk.liquid.liquid_forces",
    "hydrowalk.model.joint_limits",
    "hydrowalk.live.controls",
)


@dataclasses.dataclass
class BlockType:
    config_type: type
    factory: Callable[[Any, Any], Any]
    summary: str

    @property
    def tag(self) -> str:
        return self.config_type.__name__


class Registry:
    def __init__(self) -> None:
        self._types: dict[str, BlockType] = {}
        self._loaded = False

    def add(self, config_type: type, factory: Callable[[Any, Any], Any], summary: str = "") -> None:
        if not dataclasses.is_dataclass(config_type):
            raise TypeError(f"block config {config_type!r} must be a dataclass")
        tag = config_type.__name__
        existing = self._types.get(tag)
        if existing is not None and existing.config_type is not config_type:
            raise ValueError(f"block tag !{tag} is registered twice ({existing.config_type.__module__} and {config_type.__module__})")
        doc = (config_type.__doc__ or "").strip().splitlines()
        self._types[tag] = BlockType(config_type, factory, summary or (doc[0] if doc else ""))

    def _load(self) -> None:
        if self._loaded:
            return
        self._loaded = True
        for module in _BUILTIN_MODULES:
            importlib.import_module(module)
        for ep in entry_points(group=ENTRY_POINT_GROUP):
            obj = ep.load()
            if callable(obj) and not isinstance(obj, type):
                obj(self)

    def tags(self) -> list[str]:
        self._load()
        return sorted(self._types)

    def config_types(self) -> tuple[type, ...]:
        self._load()
        return tuple(self._types[t].config_type for t in sorted(self._types))

    def get(self, tag: str) -> BlockType:
        self._load()
        try:
            return self._types[tag]
        except KeyError:
            raise ConfigError(f"unknown block tag !{tag}; known tags: {', '.join('!' + t for t in sorted(self._types))}") from None

    def for_config(self, config: Any) -> BlockType:
        return self.get(type(config).__name__)


REGISTRY = Registry()


def register_block(factory: Callable[[Any, Any], Any], summary: str = "") -> Callable[[type], type]:
    """Class decorator for a block's config dataclass: ``@register_block(make_system)``."""

    def wrap(config_type: type) -> type:
        REGISTRY.add(config_type, factory, summary)
        return config_type

    return wrap
