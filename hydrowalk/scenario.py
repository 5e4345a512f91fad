"""Diagram files (``diagrams/*.yaml``): the typed ``Scenario`` a user runs.

A scenario names its environment and reference controllers, the run's duration,
targets, seed and start state, Drake's own plant, simulator and visualization configs
(``MultibodyPlantConfig``, ``SimulatorConfig``, ``VisualizationConfig``), and one block
per slot, chosen by tag::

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

from pydrake.geometry import Rgba
from pydrake.multibody.plant import MultibodyPlantConfig
from pydrake.systems.analysis import GetIntegrationSchemes, SimulatorConfig
from pydrake.visualization import VisualizationConfig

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


PLANT_CONTACT_MODELS = ("point", "hydroelastic_with_fallback")
"""``plant.contact_model`` values that work here (the geometry carries no hydroelastic properties)."""
PLANT_CONTACT_APPROXIMATIONS = ("lagged", "sap", "similar")
"""``plant.discrete_contact_approximation`` values: the solvers that handle the character's contacts."""


def default_plant_config() -> MultibodyPlantConfig:
    """The paper's plant: 5e-4 s steps, point contact, and output ports that report the current step."""
    return MultibodyPlantConfig(
        time_step=5e-4,
        contact_model="point",
        discrete_contact_approximation="lagged",
        penetration_allowance=1e-3,
        stiction_tolerance=1e-4,
        # The controller reads contacts of the current step, not the previous one.
        use_sampled_output_ports=False,
    )


def default_visualization_config() -> VisualizationConfig:
    """The Meshcat view: illustration geometry drawn 32 times per simulated second, nothing else."""
    return VisualizationConfig(publish_period=1 / 32, publish_proximity=False, publish_contacts=False, publish_inertia=False)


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
    plant: MultibodyPlantConfig = dataclasses.field(default_factory=default_plant_config)
    """Drake's MultibodyPlantConfig (time_step [s], contact_model, discrete_contact_approximation,
    penetration_allowance [m], stiction_tolerance [m/s], ...). Default: time_step 0.0005, point,
    lagged, 0.001, 0.0001, use_sampled_output_ports false."""
    simulator: SimulatorConfig = dataclasses.field(default_factory=SimulatorConfig)
    """Drake's SimulatorConfig (integration_scheme, max_step_size [s], accuracy [-],
    target_realtime_rate [-], ...); the plant is discrete, so it sets pacing and publishing. Default: Drake's."""
    visualization: VisualizationConfig = dataclasses.field(default_factory=default_visualization_config)
    """Drake's VisualizationConfig for the Meshcat view (publish_period [s], colours, proximity and
    contact drawing). Default: publish_period 0.03125, illustration only."""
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


def config_values(value: object) -> object:
    """Plain YAML data of a config: dataclasses and Drake's config structs (which have no ``==``)
    become mappings, so two configs compare, print and fingerprint by their values."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: config_values(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if hasattr(type(value), "__fields__"):
        return {f.name: config_values(getattr(value, f.name)) for f in type(value).__fields__}
    if isinstance(value, Rgba):
        return {"rgba": [float(x) for x in value.rgba]}
    if isinstance(value, dict):
        return {k: config_values(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [config_values(v) for v in value]
    if hasattr(value, "tolist"):  # numpy arrays and scalars
        return value.tolist()
    return value


def scenario_to_yaml(scenario: Scenario) -> str:
    """The resolved scenario as a diagram file without a base: every key and block setting spelled out."""
    from hydrowalk.yaml_io import dump_yaml

    data = {f.name: config_values(getattr(scenario, f.name)) for f in dataclasses.fields(Scenario) if f.name != "blocks"}
    data["blocks"] = {slot: Tagged(type(config).__name__, config_values(config)) for slot, config in scenario.blocks.items()}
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
    finite("fall.pelvis_height", s.fall.pelvis_height, 0.05, 2.0)
    finite("fall.max_pelvis_height", s.fall.max_pelvis_height, 0.5, 100.0)
    finite("fall.max_foot_height", s.fall.max_foot_height, 0.05, 100.0)
    if s.fall.max_pelvis_height <= s.fall.pelvis_height:
        raise ConfigError(f"{where}: fall.max_pelvis_height: {s.fall.max_pelvis_height} must be above fall.pelvis_height {s.fall.pelvis_height}")
    _validate_drake_configs(s, where, finite)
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


def _validate_drake_configs(s: Scenario, where: str, finite: typing.Callable[..., None]) -> None:
    """The values of Drake's plant, simulator and visualization configs that a run accepts."""

    def one_of(key: str, value: str, allowed: tuple[str, ...]) -> None:
        if value not in allowed:
            raise ConfigError(f"{where}: {key}: {value!r}; allowed: {', '.join(allowed)}")

    p, sim, vis = s.plant, s.simulator, s.visualization
    finite("plant.time_step", p.time_step, 1e-5, 0.01)
    finite("plant.penetration_allowance", p.penetration_allowance, 1e-6, 0.1)
    finite("plant.stiction_tolerance", p.stiction_tolerance, 1e-8, 1.0)
    finite("plant.sap_near_rigid_threshold", p.sap_near_rigid_threshold, 0.0, 1e3)
    if p.contact_model == "hydroelastic":
        raise ConfigError(
            f"{where}: plant.contact_model: 'hydroelastic' cannot work here: the character's and the floor's geometry carry"
            f" no hydroelastic properties, so no contact would form; allowed: {', '.join(PLANT_CONTACT_MODELS)}"
        )
    one_of("plant.contact_model", p.contact_model, PLANT_CONTACT_MODELS)
    one_of("plant.discrete_contact_approximation", p.discrete_contact_approximation, PLANT_CONTACT_APPROXIMATIONS)
    one_of("plant.contact_surface_representation", p.contact_surface_representation, ("polygon", "triangle"))
    one_of("simulator.integration_scheme", sim.integration_scheme, tuple(GetIntegrationSchemes()))
    finite("simulator.max_step_size", sim.max_step_size, 1e-6, 1e3)
    finite("simulator.accuracy", sim.accuracy, 1e-12, 1.0)
    finite("simulator.target_realtime_rate", sim.target_realtime_rate, 0.0, 1e3)
    if sim.start_time != 0.0:
        raise ConfigError(f"{where}: simulator.start_time: {sim.start_time}; allowed: 0 (a run starts at t = 0)")
    finite("visualization.publish_period", vis.publish_period, 1e-4, 10.0)
    finite("visualization.initial_proximity_alpha", vis.initial_proximity_alpha, 0.0, 1.0)
    if vis.publish_inertia:
        raise ConfigError(f"{where}: visualization.publish_inertia: true is not drawn by hydrowalk's view; allowed: false")
