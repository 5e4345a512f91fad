"""Diagram files (``diagrams/*.yaml``): the typed ``Scenario`` a user runs.

A scenario names its environment and reference controllers, the run's duration,
targets, plant settings, seed and start state, and one block per slot, chosen by tag::

    environment: water_0.5
    duration: 10.0
    blocks:
      controller: !StandingPd {}
      liquid: !LiquidForces {element_size: 0.02}

The block union is built from the registry at load time, so blocks from outside
packages (entry-point group ``hydrowalk.blocks``) are accepted like built-in ones.
"""

import dataclasses
import functools
import typing
from pathlib import Path

from hydrowalk.errors import ConfigError
from hydrowalk.registry import REGISTRY
from hydrowalk.yaml_io import Tagged, load_typed, merge, parse_yaml, read_yaml_file

PACKAGE_DIR = Path(__file__).resolve().parent
RESOURCE_DIRS = ("diagrams", "environments", "controllers")


@dataclasses.dataclass
class TargetChange:
    """A step change of the targets at a given simulated time."""

    time: float = 0.0
    """When the change takes effect [s]. Default 0."""
    sagittal_speed: float | None = None
    """New forward COM speed target [m/s]; unchanged when null. Default none."""
    coronal_speed: float | None = None
    """New sideways COM speed target, +y = left [m/s]; unchanged when null. Default none."""
    step_width: float | None = None
    """New step width [m]; unchanged when null. Default none."""


@dataclasses.dataclass
class Target:
    """What the controller is asked to do."""

    sagittal_speed: float = 0.6
    """Forward COM speed in the character frame [m/s]. Default 0.6."""
    coronal_speed: float = 0.0
    """Sideways COM speed in the character frame, +y = left [m/s]. Default 0."""
    step_width: float = 0.1
    """Lateral distance between the feet [m]. Default 0.1."""
    schedule: list[TargetChange] = dataclasses.field(default_factory=list)
    """Step changes over time, in time order. Default none."""
    max_speed_rate: float = 0.0
    """The commanded speeds follow a schedule change at most this fast (a ramp instead of a jump)
    [m/s per s]; 0 = jumps. Default 0."""


@dataclasses.dataclass
class PlantSettings:
    """The MultibodyPlant's discrete solver and contact."""

    time_step: float = 5e-4
    """Plant time step [s] (the paper: 5e-4). Default 0.0005."""
    contact_model: str = "point"
    """Drake contact model: point or hydroelastic_with_fallback (which falls back to point contact:
    the geometry carries no hydroelastic properties, so plain hydroelastic is refused). Default point."""
    discrete_contact_approximation: str = "lagged"
    """Drake discrete contact approximation: lagged, sap, similar. Default lagged."""
    penetration_allowance: float = 1e-3
    """Point contact stiffness is chosen so the resting character sinks about this much [m]. Default 0.001."""
    stiction_tolerance: float = 1e-4
    """Regularised friction: slip speed below which contact sticks [m/s]. Default 0.0001."""


@dataclasses.dataclass
class Start:
    """The initial state."""

    pose: str = "standing"
    """Named start pose of the character (see hydrowalk.model.poses): standing. Default standing."""
    x: float = 0.0
    """Initial pelvis position along world x [m]. Default 0."""
    sagittal_velocity: float = 0.0
    """Initial forward velocity of every body [m/s] (0 = start from rest); unused with ``at_target_speed``. Default 0."""
    at_target_speed: bool = False
    """Start moving at the target's first sagittal speed (``target.sagittal_speed``) instead of
    ``sagittal_velocity`` (docs/PARAMETERS.md). Default false."""
    joint_noise: float = 0.005
    """Standard deviation of a seeded perturbation of every joint angle [rad]. Default 0.005."""
    stance_foot_at_rest: bool = False
    """Start a moving pose with the left (stance) foot at rest and the centre of mass at the start
    speed instead of every body at that speed (docs/PARAMETERS.md). Default false."""
    approach_speed: float | None = None
    """Walk off at this sagittal target (coronal 0) and move to the run's own first targets from
    ``approach_time`` at ``approach_rate`` [m/s]; null = the run's targets from t = 0
    (docs/PARAMETERS.md). Default null."""
    approach_time: float = 5.0
    """When the commanded speeds leave ``approach_speed`` [s]. Default 5."""
    approach_rate: float = 0.25
    """How fast they then move to the run's targets [m/s per s]. Default 0.25."""


@dataclasses.dataclass
class FallDetection:
    """When a run counts as fallen and stops."""

    pelvis_height: float = 0.55
    """The pelvis origin below this height above the floor means fallen [m]. Default 0.55."""
    max_pelvis_height: float = 3.0
    """The pelvis origin above this height means the body was thrown or floated out of the
    liquid (status ``launched``) [m]. Default 3.0."""
    max_foot_height: float = 0.5
    """Both feet above this height above the floor at once means the body left the ground
    (status ``launched``; a swing foot of a walk stays below 0.3 m) [m]. Default 0.5."""
    check_period: float = 0.01
    """How often fall, divergence and logs are sampled [s]. Default 0.01."""


@dataclasses.dataclass
class Scenario:
    """One runnable diagram: blocks, environment, targets and run settings."""

    name: str = ""
    """Short name, shown in metrics and diagram graphs. Default empty."""
    description: str = ""
    """One line for people. Default empty."""
    environment: str = "dry"
    """Environment file: a name in environments/ (``water_0.5``) or a path relative to this file. Default dry."""
    controllers: list[str] = dataclasses.field(default_factory=list)
    """Reference controller files: names in controllers/ or paths relative to this file. Default none."""
    duration: float = 10.0
    """Simulated time [s]. Default 10."""
    seed: int = 0
    """Seed of every random choice (start-state perturbation); same seed, same result [-]. Default 0."""
    target: Target = dataclasses.field(default_factory=Target)
    """Targets for the controller."""
    plant: PlantSettings = dataclasses.field(default_factory=PlantSettings)
    """Plant settings."""
    start: Start = dataclasses.field(default_factory=Start)
    """Initial state."""
    fall: FallDetection = dataclasses.field(default_factory=FallDetection)
    """Fall detection and logging period."""
    blocks: dict[str, object] = dataclasses.field(default_factory=dict)
    """Slot name -> block config chosen by tag (``!StandingPd {...}``); see ``hydrowalk blocks``. Default none."""


@dataclasses.dataclass
class _NoBlock:
    """Placeholder that keeps the block type a Union (so tags parse) when only one block type is registered."""


@functools.cache
def _scenario_schema(config_types: tuple[type, ...]) -> type:
    options = config_types if len(config_types) > 1 else (*config_types, _NoBlock)
    union = typing.Union[options]  # noqa: UP007
    return dataclasses.make_dataclass(
        "Scenario",
        [("blocks", dict[str, union], dataclasses.field(default_factory=dict))],
        bases=(Scenario,),
        namespace={"__doc__": Scenario.__doc__, "__module__": __name__},
    )


def resolve_resource(name: str, kind: str, relative_to: Path | None = None) -> Path:
    """Find ``name`` of ``kind`` (diagrams, environments, controllers).

    A path that exists (absolute, relative to cwd, or relative to ``relative_to``) wins;
    otherwise ``<kind>/<name>.yaml`` is looked up next to the referencing file, in the
    checkout's top-level folder, then in the installed package's data.
    """
    candidates: list[Path] = []
    p = Path(name)
    candidates.append(p)
    if relative_to is not None:
        candidates.append(relative_to / p)
    stem = name if name.endswith(".yaml") else f"{name}.yaml"
    if relative_to is not None:
        candidates.append(relative_to.parent / kind / stem)
    candidates.append(Path.cwd() / kind / stem)
    candidates.append(PACKAGE_DIR.parent / kind / stem)
    candidates.append(PACKAGE_DIR / "data" / kind / stem)
    for c in candidates:
        if c.is_file():
            return c
    available = sorted(f.stem for f in list_resources(kind))
    raise ConfigError(f"{kind}: no file {name!r}; available {kind}: {', '.join(available) or 'none'}")


def list_resources(kind: str) -> list[Path]:
    seen: dict[str, Path] = {}
    for base in (PACKAGE_DIR / "data" / kind, PACKAGE_DIR.parent / kind, Path.cwd() / kind):
        if base.is_dir():
            for f in sorted(base.glob("*.yaml")):
                seen[f.stem] = f
    return sorted(seen.values(), key=lambda f: f.stem)


NOT_INHERITED = ("name", "description")
"""Keys a diagram never takes from its base: each file names and describes itself."""


def read_diagram(path: Path, chain: tuple[Path, ...] = ()) -> dict:
    """The raw data of a diagram file with its ``base:`` chain resolved.

    ``base: paper`` names another diagram (a file beside this one first, then looked up like
    any diagram); the file's keys are merged onto the base's: mappings key by key, a block whose tag
    stays the same field by field, a block with another tag replaces the base's, and
    ``slot: null`` under ``blocks`` drops the base's block. ``name`` and ``description`` are never
    inherited. Every file of the chain is checked against the schema on its own, so a mistake is
    reported with the file that holds it.
    """
    if path.resolve() in (p.resolve() for p in chain):
        names = " -> ".join(p.stem for p in (*chain, path))
        raise ConfigError(f"{chain[0]}: base: inheritance cycle {names}; a diagram cannot be its own base")
    data = read_yaml_file(path)
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping of keys (name, environment, blocks, ...), got a {type(data).__name__}")
    data = dict(data)
    base_name = data.pop("base", None)
    blocks = data.get("blocks")
    dropped = [slot for slot, node in blocks.items() if node is None] if isinstance(blocks, dict) else []
    if dropped and base_name is None:
        raise ConfigError(f"{path}: blocks.{dropped[0]}: null drops a block of the base diagram, but this file names no base")
    _check_blocks(data, path)
    own = dict(data)
    if dropped:
        own["blocks"] = {slot: node for slot, node in blocks.items() if node is not None}
    _check_schema(own, path)
    if base_name is None:
        return data
    if not isinstance(base_name, str) or not base_name:
        raise ConfigError(f"{path}: base: expected the name or path of a diagram, got {base_name!r}")
    sibling = path.parent / (base_name if base_name.endswith(".yaml") else f"{base_name}.yaml")
    try:
        base_path = sibling if sibling.is_file() else resolve_resource(base_name, "diagrams", path)
    except ConfigError:
        available = ", ".join(f.stem for f in list_resources("diagrams"))
        raise ConfigError(f"{path}: base: no diagram {base_name!r}; available diagrams: {available}") from None
    inherited = read_diagram(base_path, (*chain, path))
    for key in NOT_INHERITED:
        inherited.pop(key, None)
    _rebase_paths(inherited, base_path)
    merged = merge(inherited, {k: v for k, v in data.items() if k != "blocks"})
    if isinstance(blocks, dict):
        slots = dict(inherited.get("blocks") or {})
        for slot, node in blocks.items():
            if node is None:
                if slot not in slots:
                    raise ConfigError(f"{path}: blocks.{slot}: null drops a block, but {base_path.stem} has no slot {slot!r}; its slots: {', '.join(slots)}")
                del slots[slot]
            else:
                slots[slot] = merge(slots[slot], node) if slot in slots else node
        merged["blocks"] = slots
    return merged


def _rebase_paths(data: dict, base_path: Path) -> None:
    """Inherited ``environment``/``controllers`` given as paths relative to the base file stay
    pointing at the same files from the derived one (names need no change)."""

    def rebase(value: object) -> object:
        if isinstance(value, str) and ("/" in value or value.endswith(".yaml")) and not Path(value).is_absolute():
            candidate = base_path.parent / value
            if candidate.is_file():
                return str(candidate.resolve())
        return value

    if "environment" in data:
        data["environment"] = rebase(data["environment"])
    if isinstance(data.get("controllers"), list):
        data["controllers"] = [rebase(c) for c in data["controllers"]]


def _check_blocks(data: dict, where: Path | str) -> None:
    blocks = data.get("blocks", {})
    if isinstance(blocks, dict):
        for slot, node in blocks.items():
            if isinstance(node, Tagged):
                if node.tag not in REGISTRY.tags():
                    raise ConfigError(f"{where}: blocks.{slot}: unknown block tag !{node.tag}; known tags: {', '.join('!' + t for t in REGISTRY.tags())}")
            elif node is not None:
                raise ConfigError(f"{where}: blocks.{slot}: needs a block tag such as '!StandingPd {{}}'; known tags: {', '.join('!' + t for t in REGISTRY.tags())}")


def _check_schema(data: dict, where: Path | str) -> None:
    from hydrowalk.yaml_io import diagnose

    problem = diagnose(_scenario_schema(REGISTRY.config_types()), data, "")
    if problem is not None:
        key = problem.split(":")[0]
        if "unknown key; allowed keys:" in problem and "." not in key and "[" not in key:
            problem = problem.replace("allowed keys: ", "allowed keys: base, ", 1)
        raise ConfigError(f"{where}: {problem}")


def load_scenario(path: Path | str, overlays: list[str] | None = None) -> Scenario:
    """Load a diagram file (its ``base:`` chain resolved) with optional YAML overlay strings, validated."""
    path = resolve_resource(str(path), "diagrams")
    data = read_diagram(path)
    for text in overlays or []:
        extra = parse_yaml(text, f"--set {text!r}")
        if extra is not None and not isinstance(extra, dict):
            raise ConfigError(f"--set {text!r}: must be a YAML mapping such as 'duration: 5'")
        if isinstance(extra, dict) and "base" in extra:
            raise ConfigError(f"--set {text!r}: base: only a diagram file can name its base; write a diagram file with 'base: ...'")
        data = merge(data, extra or {})
    _check_blocks(data, path)
    schema = _scenario_schema(REGISTRY.config_types())
    scenario = load_typed(schema, data, str(path))
    scenario.source = str(path)  # type: ignore[attr-defined]
    validate_scenario(scenario, str(path))
    return scenario


def scenario_to_yaml(scenario: Scenario) -> str:
    """The resolved scenario as a diagram file without a base: every key and block setting spelled out."""
    from hydrowalk.yaml_io import dump_yaml

    data = {f.name: getattr(scenario, f.name) for f in dataclasses.fields(Scenario) if f.name != "blocks"}
    data = {k: dataclasses.asdict(v) if dataclasses.is_dataclass(v) else v for k, v in data.items()}
    data["blocks"] = {slot: Tagged(type(config).__name__, dataclasses.asdict(config)) for slot, config in scenario.blocks.items()}
    header = f"# {getattr(scenario, 'source', scenario.name)} resolved (base chain merged, defaults filled in)\n"
    return header + dump_yaml(data)


def validate_scenario(s: Scenario, where: str) -> None:
    import math

    def finite(key: str, v: float, low: float = -math.inf, high: float = math.inf) -> None:
        if math.isnan(v) or math.isinf(v) or not low <= v <= high:
            raise ConfigError(f"{where}: {key}: {v} must be a finite number in [{low}, {high}]")

    finite("duration", s.duration, 0.0, 1e5)
    if not 0 <= s.seed <= 2**31 - 1:
        raise ConfigError(f"{where}: seed: {s.seed} must be an integer in [0, {2**31 - 1}]")
    finite("plant.stiction_tolerance", s.plant.stiction_tolerance, 1e-8, 1.0)
    finite("fall.pelvis_height", s.fall.pelvis_height, 0.05, 2.0)
    finite("fall.max_pelvis_height", s.fall.max_pelvis_height, 0.5, 100.0)
    finite("fall.max_foot_height", s.fall.max_foot_height, 0.05, 100.0)
    if s.fall.max_pelvis_height <= s.fall.pelvis_height:
        raise ConfigError(f"{where}: fall.max_pelvis_height: {s.fall.max_pelvis_height} must be above fall.pelvis_height {s.fall.pelvis_height}")
    finite("plant.time_step", s.plant.time_step, 1e-5, 0.01)
    finite("plant.penetration_allowance", s.plant.penetration_allowance, 1e-6, 0.1)
    finite("target.sagittal_speed", s.target.sagittal_speed, -3.0, 3.0)
    finite("target.coronal_speed", s.target.coronal_speed, -3.0, 3.0)
    finite("target.step_width", s.target.step_width, 0.0, 0.6)
    finite("target.max_speed_rate", s.target.max_speed_rate, 0.0, 100.0)
    finite("start.joint_noise", s.start.joint_noise, 0.0, 0.2)
    finite("start.x", s.start.x, -1e4, 1e4)
    finite("start.sagittal_velocity", s.start.sagittal_velocity, -3.0, 3.0)
    if s.start.approach_speed is not None:
        finite("start.approach_speed", s.start.approach_speed, -3.0, 3.0)
    finite("start.approach_time", s.start.approach_time, 0.0, 1e4)
    finite("start.approach_rate", s.start.approach_rate, 1e-3, 100.0)
    finite("fall.check_period", s.fall.check_period, 1e-4, 1.0)
    models = ("point", "hydroelastic_with_fallback")
    if s.plant.contact_model == "hydroelastic":
        raise ConfigError(
            f"{where}: plant.contact_model: 'hydroelastic' cannot work here: the character's and the floor's geometry carry"
            f" no hydroelastic properties, so no contact would form; allowed: {', '.join(models)}"
        )
    if s.plant.contact_model not in models:
        raise ConfigError(f"{where}: plant.contact_model: {s.plant.contact_model!r}; allowed: {', '.join(models)}")
    approximations = ("lagged", "sap", "similar")
    if s.plant.discrete_contact_approximation not in approximations:
        raise ConfigError(f"{where}: plant.discrete_contact_approximation: {s.plant.discrete_contact_approximation!r}; allowed: {', '.join(approximations)}")
    from hydrowalk.model.poses import POSES

    if s.start.pose not in POSES:
        raise ConfigError(f"{where}: start.pose: {s.start.pose!r}; allowed: {', '.join(POSES)}")
    last = -math.inf
    for i, c in enumerate(s.target.schedule):
        finite(f"target.schedule[{i}].time", c.time, 0.0)
        if c.time < last:
            raise ConfigError(f"{where}: target.schedule[{i}].time: {c.time} comes before {last}; list changes in time order")
        last = c.time
        for key in ("sagittal_speed", "coronal_speed"):
            v = getattr(c, key)
            if v is not None:
                finite(f"target.schedule[{i}].{key}", v, -3.0, 3.0)
        if c.step_width is not None:
            finite(f"target.schedule[{i}].step_width", c.step_width, 0.0, 0.6)
    for slot, config in s.blocks.items():
        # every periodic block hands its period to Drake, which rejects a period <= 0 with an assertion
        period = getattr(config, "period", None)
        if isinstance(period, (int, float)) and not isinstance(period, bool):
            finite(f"blocks.{slot}.period", period, 1e-5, 1.0)
    if not s.blocks:
        raise ConfigError(f"{where}: blocks: no blocks; add at least a controller, e.g. 'blocks: {{controller: !StandingPd {{}}}}'")
