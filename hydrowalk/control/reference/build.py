"""Finding the reference controller of a diagram for a block factory."""

from pathlib import Path

from hydrowalk.control.reference.schema import ReferenceController, load_reference
from hydrowalk.errors import ConfigError


def scenario_reference_path(ctx, index: int = 0, override: str = "") -> Path:
    """Path of the scenario's ``index``-th reference controller (or ``override`` when given)."""
    from hydrowalk.scenario import resolve_resource

    source = Path(getattr(ctx.scenario, "source", "") or ".")
    if override:
        return resolve_resource(override, "controllers", relative_to=source)
    names = list(getattr(ctx.scenario, "controllers", []) or [])
    if len(names) <= index:
        raise ConfigError(
            f"{ctx.source}: blocks.{ctx.slot}: needs a reference controller; list one under 'controllers:' (e.g. bip_walk_simbicon)"
        )
    return resolve_resource(names[index], "controllers", relative_to=source)


def scenario_reference(ctx, index: int = 0, override: str = "") -> ReferenceController:
    """The scenario's reference controller, loaded and validated."""
    return load_reference(scenario_reference_path(ctx, index, override))
