"""One gait optimization end to end, as ``hydrowalk optimize`` runs it: load the settings,
resolve the starting reference (a complete one, or a grid variant merged onto the diagram's
standard controller), build the problem, run CMA-ES and write the optimized reference
(as a variant again when it started from one) and the run's ``result.json``."""

import dataclasses
import json
from pathlib import Path

import numpy as np

from hydrowalk.control.reference import ReferenceController, load_reference
from hydrowalk.control.reference_set import load_variant, merge_variant
from hydrowalk.errors import ConfigError
from hydrowalk.optimize.cmaes import OptimizationResult, optimize
from hydrowalk.optimize.gait_params import (
    bounds,
    parameter_vector,
    reference_to_yaml,
    variant_of,
    with_parameters,
    write_reference,
    write_variant,
)
from hydrowalk.optimize.gait_problem import OptimizationConfig, check_config, make_spec
from hydrowalk.optimize.problems import ProblemSpec, evaluate
from hydrowalk.outputs import write_atomic
from hydrowalk.scenario import Scenario, load_scenario, resolve_resource
from hydrowalk.yaml_io import dump_yaml, load_typed, load_typed_file, merge, parse_yaml


@dataclasses.dataclass
class GaitRun:
    """Everything one optimization needs, resolved and checked before any simulation."""

    scenario: Scenario
    config: OptimizationConfig
    speed: float
    water_height: float
    start_path: Path
    start: ReferenceController
    variant_roles: set[str] | None
    """Roles written back when the start is a grid variant; None: the start is a complete reference."""
    spec: ProblemSpec
    x0: np.ndarray
    bounds: tuple[np.ndarray, np.ndarray]


def load_config(config_file: str | None, overlays: list[str]) -> OptimizationConfig:
    """The optimization settings from ``config_file`` (or defaults) with YAML ``overlays``, checked."""
    if config_file:
        config = load_typed_file(OptimizationConfig, Path(config_file), overlays)
    else:
        data: dict = {}
        for text in overlays:
            data = merge(data, parse_yaml(text, f"--set {text!r}") or {})
        config = load_typed(OptimizationConfig, data, "--set")
    check_config(config, config_file or "--set")
    return config


def start_reference(path: Path, scenario: Scenario, config: OptimizationConfig) -> tuple[ReferenceController, set[str] | None]:
    """The complete starting reference, and the roles to write back when ``path`` is a variant
    (``controllers/walk_v*_h*.yaml``: merged onto the diagram's standard controller; the result is
    written as a variant again, holding the variant's roles and the free ones). ``None`` roles:
    ``path`` is a complete reference."""
    data = parse_yaml(path.read_text(), str(path)) or {}
    if "gains" in data or "step_time" in data:
        return load_reference(path), None
    if not scenario.controllers:
        raise ConfigError(f"{path}: a variant needs the diagram's standard controller; {scenario.source}: controllers: is empty")
    standard = load_reference(resolve_resource(scenario.controllers[0], "controllers", Path(scenario.source)))
    variant = load_variant(path)
    merged = merge_variant(standard, variant, str(path))
    return merged, {t.joint for t in variant.trajectories} | set(config.free.roles)


def blend_partner(config: OptimizationConfig, scenario: Scenario, speed: float) -> str:
    """The blend check's partner variant as text (checked here, so a typo fails before any run)."""
    blend = config.blend
    if not blend.partner:
        if blend.speeds:
            raise ConfigError("optimization config: blend.speeds: needs blend.partner (the neighbouring speed's variant file)")
        return ""
    path = resolve_resource(blend.partner, "controllers", Path(scenario.source))
    partner = load_variant(path)
    if not blend.speeds:
        raise ConfigError(f"optimization config: blend.speeds: empty; allowed: target speeds between {speed} and {partner.speed} m/s")
    low, high = sorted((float(speed), float(partner.speed)))
    if low == high:
        raise ConfigError(f"optimization config: blend.partner: {path} has speed {partner.speed}, the speed being optimized; allowed: a neighbouring grid speed")
    for v in blend.speeds:
        if not low <= v <= high:
            raise ConfigError(f"optimization config: blend.speeds: {v} outside [{low}, {high}]; allowed: speeds between the two gaits'")
    return path.read_text()


def optimizer_overlays(scenario: Scenario, config: OptimizationConfig) -> list[str]:
    """What the optimizer's runs change in a diagram, from the optimization settings alone
    (``single_reference``, ``walk_in``): the diagram that ships is optimized as it is otherwise."""
    overlays = []
    if config.single_reference:
        overlays += [f"blocks: {{{slot}: !SingleReference {{}}}}" for slot, block in scenario.blocks.items() if type(block).__name__ == "ReferenceCombiner"]
    if not config.walk_in and scenario.start.approach_speed is not None:
        overlays.append("start: {approach_speed: null}")
    return overlays


def prepare(diagram: str, speed: float, water_height: float, config: OptimizationConfig, where: str = "--set", start: str = "") -> GaitRun:
    """Resolve the diagram with the optimizer's overlays, the starting reference (``start``, else the
    config's, else the diagram's first controller) and the problem spec; ``where`` names the
    settings in error messages."""
    target = f"target: {{sagittal_speed: {speed!r}}}"
    overlays = [target, *optimizer_overlays(load_scenario(diagram, [target]), config)]
    scenario = load_scenario(diagram, overlays)
    start_name = start or config.start_reference or (scenario.controllers[0] if scenario.controllers else "")
    if not start_name:
        raise ConfigError(f"{scenario.source}: controllers: empty; give --start REFERENCE")
    start_path = resolve_resource(start_name, "controllers", Path(scenario.source))
    reference, roles = start_reference(start_path, scenario, config)
    x0 = parameter_vector(reference, config.free, where)
    lo, hi = bounds(reference, config.free)
    spec = make_spec(
        str(scenario.source),
        overlays,
        scenario.environment,
        [f"liquid: {{height: {water_height!r}, profile: []}}"],
        reference_to_yaml(reference) if roles is not None else start_path.read_text(),
        dump_yaml(dataclasses.asdict(config)),
        blend_partner(config, scenario, speed),
    )
    return GaitRun(scenario, config, speed, water_height, start_path, reference, roles, spec, x0, (lo, hi))


def score(run: GaitRun) -> dict:
    """Eq. (2) of the starting reference (one evaluation, nothing written)."""
    fitness, details = evaluate(run.spec, run.x0)
    return {"reference": str(run.start_path), "speed": run.speed, "water_height": run.water_height, "fitness": fitness, "details": details}


def write_candidate(run: GaitRun, x: np.ndarray, fitness: float, info: dict, out: Path, command: str) -> None:
    """Write the reference of parameter vector ``x`` to ``out`` with its provenance in the header."""
    config = run.config
    ref = with_parameters(run.start, config.free, x)
    ref.name = out.stem
    ref.description = f"optimized for {run.speed} m/s in {run.water_height} m of water (eq. 2, weights {config.weights})"
    header = f"Optimized by: {command}\nStart: {run.start_path.name}; seed {config.cma.seed}; best fitness {fitness:.6g}; details {json.dumps(info)}"
    if run.variant_roles is None:
        write_reference(ref, out, header)
    else:
        ref.source = f"hydrowalk optimize (CMA-ES, eq. 2) from {run.start_path.name}"
        write_variant(
            variant_of(ref, run.variant_roles, run.speed, run.water_height),
            out,
            header + "\nVariant of the diagram's standard controller: lists only what differs.",
        )


def optimize_gait(run: GaitRun, out: Path, work: Path, executor, command: str, resume: bool = False) -> OptimizationResult:
    """CMA-ES from the start; every new best is written to ``out``; ``work`` holds the checkpoint,
    the history and ``result.json``."""
    result = optimize(
        run.spec,
        run.x0,
        run.config.cma,
        work,
        executor,
        resume=resume,
        bounds=run.bounds,
        on_best=lambda x, f, info: write_candidate(run, x, f, info, out, command),
    )
    summary = {
        "best_f": result.best_f,
        "best_info": result.best_info,
        "start_f": result.start_f,
        "generations": result.generations,
        "evaluations": result.evaluations,
        "wall_time": result.wall_time,
        "command": command,
    }
    write_atomic(work / "result.json", json.dumps(summary, indent=1) + "\n")
    return result
