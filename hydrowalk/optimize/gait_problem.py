"""The gait optimization problem of the paper's section 6, as a ``ProblemSpec`` kind.

A worker gets the diagram, its overlays, the starting reference (YAML text), the
free-knot selection and the objective settings, and for each parameter vector writes
the candidate reference to its own scratch file, runs the diagram with it (the
diagram is rebuilt per candidate — about 0.1 s against 10 s of simulation — because
reference trajectories are compiled into the pose-target block at build time), and
scores eq. (2) over the evaluation window: ``settle_steps`` foot strikes to settle,
then ``evaluation_time`` seconds.

Blend check (``blend``, a departure from the paper found here): eq. (2) scores one gait at
one speed, but ``!ReferenceCombiner`` walks the speeds between grid points on a square-law
mix of two gaits. Optima that each walked at their own speed ran away and fell when blended
(docs/OPTIMIZATION.md). With a ``blend.partner`` (the neighbouring speed's variant at the
same height) each candidate is also run in the diagram with the combiner over the two of
them, at every ``blend.speeds`` target, and those eq. (2) scores (graded penalties and all)
are added to its own.

Extra speeds (``extra_speeds``): the candidate also walks alone at other targets, for a gait
the combiner uses unblended (the grid's fastest, at any faster target); those scores are added too.
"""

import dataclasses
import math
import os
import tempfile
from pathlib import Path

import numpy as np

from hydrowalk.errors import ConfigError
from hydrowalk.optimize.gait_params import FreeKnots, variant_of, with_parameters, write_reference, write_variant
from hydrowalk.optimize.objective import (
    PAPER_IPM_OFFSET_WEIGHT,
    WEIGHT_PRESETS,
    ObjectiveWeights,
    acceleration_cost,
    drag_torque_norms,
    joint_torque_norms,
    motion_cost,
    penalty,
)
from hydrowalk.optimize.problems import ProblemSpec, problem_kind
from hydrowalk.optimize.settings import CmaSettings


@dataclasses.dataclass
class BlendCheck:
    """Score the candidate blended with its neighbouring grid gait too (see the module docstring)."""

    partner: str = ""
    """Variant file (``controllers/walk_v*_h*.yaml`` format) of the neighbouring speed at this
    height; empty = no blend check. Default empty."""
    speeds: list[float] = dataclasses.field(default_factory=list)
    """Target speeds between the two gaits' speeds at which the blend is scored [m/s]. Default none."""


@dataclasses.dataclass
class OptimizationConfig:
    """An optimization run (``hydrowalk optimize --config FILE``)."""

    free: FreeKnots = dataclasses.field(default_factory=FreeKnots)
    """Which knots move."""
    cma: CmaSettings = dataclasses.field(default_factory=CmaSettings)
    """CMA-ES settings (popsize 0 = 4 + 3 ln N)."""
    weights: str = "default"
    """Objective weights (eta, beta, gamma): default (3, 6, 1), drag (2, 8, 1), energy (4, 5, 1)."""
    ipm_offset_weight: float = PAPER_IPM_OFFSET_WEIGHT
    """Factor w of R_ipm_alt = ||Delta|| / 0.09 in eq. (2)'s (1 + w R_ipm_alt) [-]. A gait that walks its
    speed only with a large learned foot-placement offset Delta_s hands that offset to the next gait
    at a target change, and Delta_s unlearns at beta (V - V_d) a step (a 0.25 m 0.3 m/s optimum
    of eq. (2) with w = 0.1 walks with Delta_s = 0.074 m, the 0.7 m/s gait with 0.036,
    and the switch 0.3 -> 0.7 m/s takes 9 steps; docs/PAPER.md#ipm-offset-weight-in-the-objective). Default 0.1 (paper)."""
    settle_steps: int = 10
    """Foot strikes before the evaluation window opens (paper: 10)."""
    max_settle_time: float = 12.0
    """The window opens at this time at the latest, strikes or not [s]."""
    evaluation_time: float = 5.0
    """Length of the evaluation window (paper: 5 s) [s]."""
    post_window_time: float | None = None
    """Stop each run this long after its window ends (a fall in that time still counts as one)
    [s]. None: every run lasts ``max_settle_time + evaluation_time`` wherever its window ends,
    as in the optimizations that made the grid's gaits without this stop (their checkpoints resume with it).
    Default None."""
    start_reference: str = ""
    """Starting reference controller (name or path); empty = the diagram's first controller."""
    blend: BlendCheck = dataclasses.field(default_factory=BlendCheck)
    """Also score the candidate blended with the neighbouring speed's gait. Default off."""
    extra_speeds: list[float] = dataclasses.field(default_factory=list)
    """Also score the candidate alone at these target speeds and add those eq. (2) scores [m/s]:
    e.g. 0.8 for a 0.7 m/s gait, which the combiner uses unblended at any faster target. Default none."""
    single_reference: bool = True
    """The candidate drives the walk alone: in the optimizer's runs a ``!ReferenceCombiner`` slot of the
    diagram runs as ``!SingleReference {}`` (the combiner would blend the grid instead). Default true."""
    walk_in: bool = False
    """Keep the diagram's walk-in (``start.approach_speed``) in the optimizer's runs; false starts
    each run at the candidate's own speed. Default false."""


def evaluation_window(time: np.ndarray, gait_phase: np.ndarray | None, settle_steps: int, max_settle_time: float) -> float:
    """Start of the evaluation window: the ``settle_steps``-th foot strike, or ``max_settle_time``."""
    if gait_phase is not None and len(gait_phase):
        steps = gait_phase[:, 2]
        reached = np.flatnonzero(steps >= steps[0] + settle_steps)
        if reached.size:
            return float(min(time[reached[0]], max_settle_time))
    return float(max_settle_time)


def check_config(config: OptimizationConfig, where: str) -> None:
    """One line naming the key for a value no run can use."""
    if config.settle_steps < 0:
        raise ConfigError(f"{where}: settle_steps: {config.settle_steps}; allowed: an integer >= 0")
    for key in ("max_settle_time", "evaluation_time"):
        value = getattr(config, key)
        if not (math.isfinite(value) and value > 0):
            raise ConfigError(f"{where}: {key}: {value}; allowed: a finite number > 0 [s]")
    w = config.ipm_offset_weight
    if not (math.isfinite(w) and w >= 0):
        raise ConfigError(f"{where}: ipm_offset_weight: {w}; allowed: a finite number >= 0 (paper: 0.1)")
    for v in config.extra_speeds:
        if not (math.isfinite(v) and v > 0):
            raise ConfigError(f"{where}: extra_speeds: {v}; allowed: finite target speeds > 0 [m/s]")
    post = config.post_window_time
    if post is not None and not (math.isfinite(post) and post >= 0):
        raise ConfigError(f"{where}: post_window_time: {post}; allowed: a finite number >= 0 [s], or null (run to max_settle_time + evaluation_time)")


class StopAfterWindow:
    """``run_scenario``'s ``stop_when``: true once the run is ``post_window_time`` past its window's end.

    The window is found on the telemetry rows logged so far with ``evaluation_window``, which on
    any prefix holding the settling strike gives what it gives on the whole log, so the scored
    window is the one the early stop waited for.
    """

    def __init__(self, config: OptimizationConfig) -> None:
        self._config = config
        self._stop_at: float | None = None

    def __call__(self, built) -> bool:
        rows = built.telemetry.rows
        times = rows.get("time")
        if not times:
            return False
        config, t = self._config, times[-1]
        if self._stop_at is None:
            phases = rows.get("gait_phase")
            settled = t >= config.max_settle_time or (bool(phases) and phases[-1][2] >= phases[0][2] + config.settle_steps)
            if not settled:
                return False
            start = evaluation_window(np.asarray(times), np.asarray(phases) if phases else None, config.settle_steps, config.max_settle_time)
            self._stop_at = start + config.evaluation_time + float(config.post_window_time or 0.0)
        return t >= self._stop_at - 1e-9


def gait_fitness(logs: dict, metrics: dict, config: OptimizationConfig, joint_slices: list[slice], joint_masses: np.ndarray, target_speed: float) -> tuple[float, dict]:
    """Eq. (2) over the window, with the graded penalties of ``objective.penalty``."""
    time = logs.get("time", np.zeros(0))
    duration = config.max_settle_time + config.evaluation_time
    start = evaluation_window(time, logs.get("gait_phase"), config.settle_steps, config.max_settle_time)
    end = start + config.evaluation_time
    fell = metrics["status"] != "ok" or (time.size == 0) or time[-1] < end - 0.02
    if fell:
        t_fall = metrics.get("fall_time") or (float(time[-1]) if time.size else 0.0)
        return penalty(True, t_fall, duration, 0, 0.0, target_speed), {"status": metrics["status"], "fall_time": t_fall}
    window = (time >= start) & (time < end)
    dt = float(time[1] - time[0])
    from hydrowalk.metrics import character_frame_velocity

    sag, _ = character_frame_velocity(logs["com_velocity"], logs["heading"])
    speed_error = abs(float(np.mean(sag[window])) - target_speed)
    recovery = logs.get("recovery")
    n_recovery = 0
    if recovery is not None:
        flags = recovery[window, 0] > 0.5
        n_recovery = int(np.count_nonzero(flags[1:] & ~flags[:-1]) + flags[0])
    n = int(np.count_nonzero(window))
    tau = logs["applied_generalized_force"][window][:, 6:]
    energy = joint_torque_norms(tau, joint_slices)
    drag = drag_torque_norms(logs["drag_torque_about_parent"][window]) if "drag_torque_about_parent" in logs else np.zeros(n)
    qd = logs["joint_velocities"]
    qdd = np.gradient(qd, dt, axis=0)[window]
    if "joint_targets" in logs:
        nd = qd.shape[1]
        qdd_d = np.gradient(logs["joint_targets"][:, nd : 2 * nd], dt, axis=0)[window]
    else:
        qdd_d = np.zeros_like(qdd)
    acc = acceleration_cost(qdd, qdd_d, joint_slices, joint_masses)
    if "ipm_offset" in logs:
        offset = logs["ipm_offset"][window]
    elif "foot_placement_state" in logs:  # !ImmersedIpm: [falling, Delta_s sagittal, Delta_s coronal]
        offset = logs["foot_placement_state"][window][:, 1:3]
    else:
        offset = None
    w = ObjectiveWeights(*WEIGHT_PRESETS[config.weights])
    motion = motion_cost(dt, w, energy, drag, acc, offset, config.ipm_offset_weight)
    extra = penalty(False, None, duration, n_recovery, speed_error, target_speed)
    details = {
        "status": "ok",
        "motion_cost": motion,
        "penalty": extra,
        "speed_error": speed_error,
        "recovery_steps": n_recovery,
        "energy": float(np.sum(energy) * dt),
        "drag": float(np.sum(drag) * dt),
        "acc": float(np.sum(acc) * dt),
        "window_start": start,
        "max_swing_foot_height": metrics.get("max_swing_foot_height"),
    }
    return motion + extra, details


def make_spec(
    diagram: str,
    overlays: list[str],
    environment: str,
    environment_overlays: list[str],
    reference_yaml: str,
    config_yaml: str,
    partner_yaml: str = "",
) -> ProblemSpec:
    payload = (
        ("diagram", diagram),
        ("overlays", "\n---\n".join(overlays)),
        ("environment", environment),
        ("environment_overlays", "\n---\n".join(environment_overlays)),
        ("reference", reference_yaml),
        ("config", config_yaml),
        ("blend_partner", partner_yaml),
    )
    return ProblemSpec("gait", payload, module=__name__)


@problem_kind("gait")
def _gait(spec: ProblemSpec):
    import logging

    from hydrowalk.control.reference import load_reference
    from hydrowalk.environment import load_environment
    from hydrowalk.runner import run_scenario
    from hydrowalk.scenario import load_scenario, resolve_resource
    from hydrowalk.yaml_io import load_typed, parse_yaml

    logging.getLogger("drake").setLevel(logging.ERROR)
    config = load_typed(OptimizationConfig, parse_yaml(spec.get("config") or "{}", "optimization config") or {}, "optimization config")
    split = lambda text: [t for t in (text or "").split("\n---\n") if t.strip()]  # noqa: E731
    scratch = Path(tempfile.mkdtemp(prefix=f"hydrowalk_gait_{os.getpid()}_"))
    base_path = scratch / "start.yaml"
    base_path.write_text(spec.get("reference") or "")
    base = load_reference(base_path)
    overlays = [*split(spec.get("overlays")), f"duration: {config.max_settle_time + config.evaluation_time}"]
    scenario = load_scenario(spec.get("diagram"), overlays)
    environment = load_environment(resolve_resource(spec.get("environment"), "environments"), split(spec.get("environment_overlays")))
    target_speed = scenario.target.sagittal_speed

    standard = list(scenario.controllers)
    blends = []
    partner = None
    if (spec.get("blend_partner") or "").strip() and config.blend.speeds:
        from hydrowalk.control.reference_set import load_variant

        blend_dir = scratch / "blend"
        blend_dir.mkdir()
        (blend_dir / "blend_partner.yaml").write_text(spec.get("blend_partner"))
        partner = load_variant(blend_dir / "blend_partner.yaml")
        combiner = f"blocks: {{combiner: !ReferenceCombiner {{pattern: 'blend_*', directory: {str(blend_dir)!r}}}}}"
        for speed in config.blend.speeds:
            blended = load_scenario(spec.get("diagram"), [*overlays, f"target: {{sagittal_speed: {float(speed)!r}}}", combiner])
            blended.controllers = standard
            blends.append((float(speed), blended))

    extras = [(float(v), load_scenario(spec.get("diagram"), [*overlays, f"target: {{sagittal_speed: {float(v)!r}}}"])) for v in config.extra_speeds]

    def score(result, speed: float) -> tuple[float, dict]:
        model = result.built.model
        slices, masses = [], []
        for j in model.spec.joints:
            vs = model.velocity_slice(j.name)
            slices.append(slice(vs.start - 6, vs.stop - 6))
            masses.append(model.spec.body(j.child).mass)
        return gait_fitness(result.logs, result.metrics, config, slices, np.asarray(masses), speed)

    def run(walk):
        stop = StopAfterWindow(config) if config.post_window_time is not None else None
        return run_scenario(walk, environment, progress=False, stop_when=stop)

    def summary(speed: float, fitness: float, details: dict) -> dict:
        return {"speed": speed, "fitness": fitness, **{k: details[k] for k in ("status", "fall_time", "speed_error") if k in details}}

    def evaluate(x: np.ndarray) -> tuple[float, dict]:
        candidate = scratch / "candidate.yaml"
        reference = with_parameters(base, config.free, x)
        write_reference(reference, candidate)
        scenario.controllers = [str(candidate), *standard[1:]]
        fitness, details = score(run(scenario), target_speed)
        if extras:
            details["extra"] = []
            for speed, alone in extras:
                alone.controllers = [str(candidate), *standard[1:]]
                f, d = score(run(alone), speed)
                fitness += f
                details["extra"].append(summary(speed, f, d))
        if blends:
            roles = {t.joint for t in reference.trajectories}
            write_variant(variant_of(reference, roles, target_speed, partner.water_height), scratch / "blend" / "blend_candidate.yaml")
            details["blend"] = []
            for speed, blended in blends:
                f, d = score(run(blended), speed)
                fitness += f
                details["blend"].append(summary(speed, f, d))
        return fitness, details

    return evaluate
