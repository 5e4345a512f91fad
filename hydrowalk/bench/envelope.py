"""``hydrowalk envelope``: the capability envelope against the paper's section 8.2.

Each cell is one run (default 30 s) of a diagram under one condition and seed. Cells run
in parallel in a process pool (fresh interpreters; each builds its own diagrams), show
progress, and are cached one JSON file per cell, keyed by the cell's full definition,
so an interrupted sweep resumes where it stopped and a finished cell is never
recomputed. The cache lives in a folder named after a fingerprint of the code and the
YAML it runs (``code_fingerprint``): after a change to a controller, a gait or a block,
cells are computed afresh instead of being read from a stale run. A cell passes when the character does not fall and its sagittal speed
error is at most 0.05 m/s (5 % of the target above 1 m/s).
"""

import concurrent.futures
import contextlib
import dataclasses
import hashlib
import json
import math
import os
import re
import time
import traceback
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import yaml

SWEEP_NAMES = ("sagittal", "coronal", "liquid", "push", "ramp")
"""The sweeps of the full envelope, in the order ``make_cells`` builds them."""
SPEEDS = tuple(round(0.1 * i, 1) for i in range(1, 13))
HEIGHTS = (0.0, 0.25, 0.5, 0.75, 1.0)
CORONAL = (-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3)
DENSITY_FACTORS = (1.0, 1.5, 2.0)
VISCOSITY_FACTORS = (1.0, 3.0, 5.0)
PUSH_SPEEDS = (4.0, 5.4, 6.0, 7.0, 8.0)
PUSH_DIRECTIONS = ("front", "back", "left", "right")
APPROACH_SPEED = 0.6
"""Sagittal and coronal cells start walking at this target [m/s] and then ramp to theirs."""
APPROACH_TIME = 5.0
"""When the ramp towards the cell's target starts [s]: after the start's first 8 or so steps, as the
paper lets a walk settle 10 steps before it measures. A ramp from 0.5 s, overlapping the start, lost 0.8 m/s in 0.5 m of water and 0.9-1.0 m/s in 0.25 m, which walk
from 5 s (docs/PAPER.md#start-at-the-target-speed)."""
APPROACH_RATE = 0.25
"""How fast the commanded speeds ramp to the cell's targets [m/s per s]."""


LIQUID_SWITCH_TIME = 3.0
"""Liquid cells start in water and switch to their density and viscosity at this time [s]
(from the start, a mid-stride start state made for water meets the thicker liquid within a
step: every such run fell in 1.0-2.1 s, which measured the start, not the liquid)."""


def approach(sagittal: float, coronal: float = 0.0) -> str:
    """Target overlay of a speed cell: walk off at APPROACH_SPEED, then ramp to the cell's
    speeds at APPROACH_RATE (a jump from the start speed to 0.1 or 1.2 m/s tests the start,
    not the speed). The ramp ends within 3 s, long before the second half the error is taken over."""
    change = f"{{time: {APPROACH_TIME}, sagittal_speed: {sagittal}, coronal_speed: {coronal}}}"
    return f"target: {{sagittal_speed: {APPROACH_SPEED}, coronal_speed: 0.0, max_speed_rate: {APPROACH_RATE}, schedule: [{change}]}}"


def approach_time_of(results: list[dict]) -> float | None:
    """When the speed cells of an envelope's results began their ramp [s] (read from the
    cells' own target overlays, so a report states what was run), None without speed cells."""
    for r in results:
        if r["cell"]["sweep"] not in ("sagittal", "coronal"):
            continue
        for overlay in r["cell"]["overlays"]:
            doc = yaml.safe_load(overlay)
            schedule = doc.get("target", {}).get("schedule") if isinstance(doc, dict) else None
            if schedule:
                return float(schedule[0]["time"])
    return None


@dataclasses.dataclass(frozen=True)
class Cell:
    sweep: str
    """Which sweep the cell belongs to (sagittal, coronal, liquid, push, ramp)."""
    diagram: str
    environment: str
    seed: int
    duration: float
    overlays: tuple[str, ...] = ()
    """YAML overlays on the diagram file."""
    environment_overlays: tuple[str, ...] = ()
    """YAML overlays on the environment file."""
    labels: tuple[tuple[str, float | str], ...] = ()
    """The condition, for tables and plots: (name, value) pairs."""

    def key(self) -> str:
        return hashlib.sha256(json.dumps(dataclasses.asdict(self), sort_keys=True).encode()).hexdigest()[:20]


def speed_tolerance(target: float) -> float:
    """The envelope's pass threshold for a speed error at ``target`` [m/s]: 0.05 m/s, 5 % above 1 m/s."""
    return 0.05 * abs(target) if abs(target) > 1.0 else 0.05


def cell_passes(metrics: dict, sweep: str = "sagittal") -> bool:
    """No fall and the sagittal speed error within ``speed_tolerance``; coronal cells must
    also hold their sideways target within the same tolerance."""
    if sweep == "random":
        return random_run_passes(metrics)
    if metrics.get("status") != "ok":
        return False
    checks = [("sagittal_speed_error", "target_sagittal_speed")]
    if sweep == "coronal":
        checks.append(("coronal_speed_error", "target_coronal_speed"))
    for error_key, target_key in checks:
        error = metrics.get(error_key)
        if error is None or not error <= speed_tolerance(metrics.get(target_key) or 0.0):
            return False
    return True


def make_cells(diagram: str, baseline: str | None, seeds: tuple[int, ...], duration: float, quick: bool = False) -> list[Cell]:
    cells: list[Cell] = []

    def add(sweep: str, env: str, overlays: list[str], env_overlays: list[str], labels: dict, diagram_name: str = diagram) -> None:
        for seed in seeds:
            cells.append(Cell(sweep, diagram_name, env, seed, duration, tuple(overlays), tuple(env_overlays), tuple(labels.items())))

    speeds = (0.3, 0.6, 0.9) if quick else SPEEDS
    heights = (0.0, 0.5) if quick else HEIGHTS
    for h in heights:
        for v in speeds:
            add("sagittal", "dry", [approach(v)], [f"liquid: {{height: {h}}}"], {"speed": v, "height": h})
    if quick:
        return cells
    for h in (0.0, 0.5, 1.0):
        for c in CORONAL:
            add("coronal", "dry", [approach(0.6, c)], [f"liquid: {{height: {h}}}"], {"coronal": c, "height": h})
    for h in (0.5, 0.75):
        for d in DENSITY_FACTORS:
            for mu in VISCOSITY_FACTORS:
                change = f"{{time: {LIQUID_SWITCH_TIME}, density: {1000.0 * d}, viscosity: {mu}}}"
                add("liquid", "dry", ["target: {sagittal_speed: 0.6}"], [f"liquid: {{height: {h}, schedule: [{change}]}}"], {"height": h, "density": d, "viscosity": mu})
    for h in (0.0, 0.5):
        for s in PUSH_SPEEDS:
            for direction in PUSH_DIRECTIONS:
                push = f"pushes: [{{time: {duration / 2}, mass: 5.0, speed: {s}, direction: {direction}}}]"
                add("push", "dry", ["target: {sagittal_speed: 0.6}"], [f"liquid: {{height: {h}}}", push], {"height": h, "push_speed": s, "direction": direction})
    for name in [diagram] + ([baseline] if baseline else []):
        add("ramp", "pool_ramp", ["target: {sagittal_speed: 0.6}"], [], {"diagram": name}, diagram_name=name)
    return cells


def run_cell(cell: Cell) -> dict:
    """Worker: one run; never raises (errors become status 'error' in the result)."""
    import logging

    logging.getLogger("drake").setLevel(logging.ERROR)
    t0 = time.perf_counter()
    try:
        from hydrowalk.environment import load_environment
        from hydrowalk.runner import run_scenario
        from hydrowalk.scenario import load_scenario, resolve_resource

        scenario = load_scenario(cell.diagram, [*cell.overlays, f"duration: {cell.duration}", f"seed: {cell.seed}"])
        env = load_environment(resolve_resource(cell.environment, "environments"), list(cell.environment_overlays))
        result = run_scenario(scenario, env, progress=False)
        metrics = result.metrics
        logs = result.logs
        series = {}
        if cell.sweep == "push" and "time" in logs:
            from hydrowalk.metrics import character_frame_velocity

            sag, _ = character_frame_velocity(logs["com_velocity"], logs["heading"])
            series = {"time": logs["time"][::5].round(3).tolist(), "sagittal_speed": sag[::5].round(4).tolist()}
    except Exception as e:
        metrics = {"status": "error", "fell": False, "reason": f"{type(e).__name__}: {e}", "traceback": traceback.format_exc(limit=3)}
        series = {}
    return {"cell": dataclasses.asdict(cell), "key": cell.key(), "metrics": metrics, "passed": cell_passes(metrics, cell.sweep), "series": series, "cell_wall_time": time.perf_counter() - t0}


def fingerprint_sources() -> list[Path]:
    """Files whose content decides a cell's result: the package's code and data, and the
    checkout's diagrams, environments and controllers next to it."""
    package = Path(__file__).resolve().parents[1]
    files = [p for p in package.rglob("*") if p.suffix in (".py", ".yaml") and "__pycache__" not in p.parts]
    for folder in ("diagrams", "environments", "controllers"):
        files += sorted((package.parent / folder).glob("*.yaml"))
    return sorted(set(files))


def code_fingerprint(files: list[Path] | None = None) -> str:
    """Short SHA-256 over the names and contents of ``files`` (default ``fingerprint_sources()``)."""
    h = hashlib.sha256()
    for path in files if files is not None else fingerprint_sources():
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()[:12]


def source_commit() -> str | None:
    """Short git commit of the checkout the package runs from (with "+changes" when the
    tracked files differ from it); None outside a git checkout."""
    import subprocess

    root = Path(__file__).resolve().parents[2]
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "--short", "HEAD"], capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None
    return commit + ("+changes" if dirty else "")


def run_cell_checked(cell: Cell, fingerprint: str) -> dict:
    """Worker on a cluster: refuses to run when its own checkout's fingerprint differs from the
    client's (a machine with other code would fill the cache with another program's results)."""
    own = code_fingerprint()
    if own != fingerprint:
        metrics = {"status": "error", "fell": False, "reason": f"worker code fingerprint {own} differs from the client's {fingerprint}"}
        return {"cell": dataclasses.asdict(cell), "key": cell.key(), "metrics": metrics, "passed": False, "series": {}, "cell_wall_time": 0.0}
    return run_cell(cell)


def run_envelope(
    cells: list[Cell],
    cache_dir: Path,
    workers: int | None = None,
    progress: bool = True,
    fingerprint: str | None = None,
    dask_address: str | None = None,
) -> list[dict]:
    """Run the cells not yet in the cache (a local process pool, or the Dask scheduler at
    ``dask_address``, tcp://HOST:PORT) and return every cell's result in ``cells``' order. The
    client writes the cache either way; results a worker could not trust (another checkout) are
    returned but not cached."""
    fingerprint = fingerprint or code_fingerprint()
    cache_dir = Path(cache_dir) / fingerprint
    cache_dir.mkdir(parents=True, exist_ok=True)
    results: dict[str, dict] = {}
    todo = []
    for cell in cells:
        path = cache_dir / f"{cell.key()}.json"
        if path.exists():
            results[cell.key()] = json.loads(path.read_text())
        else:
            todo.append(cell)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(cells), initial=len(cells) - len(todo), unit="cell", desc="envelope")
    if todo:
        with _executor(workers, dask_address) as pool:
            if dask_address:
                futures = {pool.submit(run_cell_checked, c, fingerprint): c for c in todo}
            else:
                futures = {pool.submit(run_cell, c): c for c in todo}
            for future in concurrent.futures.as_completed(futures):
                out = future.result()
                if not str(out["metrics"].get("reason", "")).startswith("worker code fingerprint"):
                    tmp = cache_dir / f"{out['key']}.json.tmp"
                    tmp.write_text(json.dumps(out))
                    os.replace(tmp, cache_dir / f"{out['key']}.json")
                results[out["key"]] = out
                if bar is not None:
                    bar.update(1)
    if bar is not None:
        bar.close()
    return [results[c.key()] for c in cells]


@contextlib.contextmanager
def _executor(workers: int | None, dask_address: str | None) -> Iterator[concurrent.futures.Executor]:
    if dask_address:
        from hydrowalk.optimize.executors import make_executor

        executor = make_executor(dask_address=dask_address)
        try:
            with executor:
                yield executor
        finally:
            executor._hydrowalk_client.close()
        return
    from hydrowalk.process_pool import process_pool

    with process_pool(workers) as pool:
        yield pool


def summarize(results: list[dict]) -> dict:
    """Group seeds of the same condition: fall rate, mean speed error, recovery steps, push
    response. Pass/fail is judged again from each cell's metrics with ``cell_passes``, so a
    summary of cached cells always applies the current rule."""
    groups: dict[tuple, list[dict]] = {}
    for r in results:
        c = r["cell"]
        key = (c["sweep"], c["diagram"], json.dumps(c["labels"]))
        groups.setdefault(key, []).append(r)
    rows = []
    for (sweep, diagram, labels), rs in groups.items():
        ms = [r["metrics"] for r in rs]
        errors = [m.get("sagittal_speed_error") for m in ms if m.get("sagittal_speed_error") is not None]
        coronal = [m.get("coronal_speed_error") for m in ms if m.get("coronal_speed_error") is not None]
        deviations = [m["max_speed_deviation_after_push"] for m in ms if m.get("max_speed_deviation_after_push") is not None]
        rows.append(
            {
                "sweep": sweep,
                "diagram": diagram,
                **dict(json.loads(labels)),
                "runs": len(rs),
                "fall_rate": float(np.mean([m.get("status") != "ok" for m in ms])),
                "passed_all": all(cell_passes(m, sweep) for m in ms),
                "seeds_passed": sum(cell_passes(m, sweep) for m in ms),
                "sagittal_speed_error": float(np.mean(errors)) if errors else None,
                "coronal_speed_error": float(np.mean(coronal)) if coronal else None,
                "recovery_steps": float(np.mean([m.get("recovery_steps") or 0 for m in ms])),
                "fall_times": [m.get("fall_time") for m in ms],
                "max_speed_deviation_after_push": float(np.mean(deviations)) if deviations else None,
                "steps_to_recover": [m.get("steps_to_recover") for m in ms] if sweep == "push" else None,
                "statuses": [m.get("status") for m in ms],
            }
        )
    return {"rows": rows}


# The randomized envelope: conditions drawn uniformly from the paper's domain.
RANDOM_DURATION = 60.0
"""Simulated time of each random run [s]."""
RANDOM_SPEED_RANGE = (0.2, 0.8)
"""Sagittal target speeds at any water height [m/s]."""
SHALLOW_HEIGHT = 0.45
"""Water at or below this height is below the knee [m]: faster and wider speeds are allowed there."""
SHALLOW_MAX_SPEED = 1.0
"""Highest sagittal target speed below the knee [m/s]."""
MAX_HEIGHT = 1.0
"""Deepest water of the domain [m]."""
CORONAL_BOUND = 0.1
"""Coronal target speeds lie within +-this [m/s] ..."""
SHALLOW_CORONAL_BOUND = 0.2
"""... and within +-this below the knee [m/s]."""
DENSITY_RANGE = (1000.0, 1500.0)
"""Liquid density [kg/m^3]."""
VISCOSITY_RANGE = (1.0, 3.0)
"""Liquid viscosity factor [-]."""
MAX_DRAG_FACTOR = 3.0
"""Upper bound of density / 1000 x viscosity, the paper's strongest single change [-]."""
EVENT_KINDS = ("none", "speed", "liquid", "height", "ball")
"""A random run holds at most one event; each kind (or none) is equally likely."""
EVENT_EARLIEST = 10.0
"""Events happen after this time [s] ..."""
EVENT_MARGIN = 10.0
"""... and at least this long before the run's end, so that a recovery can be seen [s]."""
MAX_HEIGHT_CHANGE = 0.3
"""Largest change of the water height an event makes [m]."""
BALL_MASS = 5.0
"""Mass of the thrown ball [kg]."""
BALL_SPEED_RANGE = (2.0, 6.0)
"""Horizontal speed of the thrown ball [m/s]."""
WILSON_Z = 1.959963984540054
"""Standard normal quantile of a two-sided 95 % interval."""


def max_sagittal_speed(height: float) -> float:
    """Highest sagittal target of the domain at ``height`` [m/s]."""
    return SHALLOW_MAX_SPEED if height <= SHALLOW_HEIGHT else RANDOM_SPEED_RANGE[1]


def coronal_bound(height: float) -> float:
    """Largest |coronal target| of the domain at ``height`` [m/s]."""
    return SHALLOW_CORONAL_BOUND if height <= SHALLOW_HEIGHT else CORONAL_BOUND


def in_domain(height: float, sagittal: float, coronal: float, density: float, viscosity: float) -> bool:
    """Whether a condition lies in the randomized envelope's domain."""
    return (
        0.0 <= height <= MAX_HEIGHT
        and RANDOM_SPEED_RANGE[0] <= sagittal <= max_sagittal_speed(height)
        and abs(coronal) <= coronal_bound(height)
        and DENSITY_RANGE[0] <= density <= DENSITY_RANGE[1]
        and VISCOSITY_RANGE[0] <= viscosity <= VISCOSITY_RANGE[1]
        and density / 1000.0 * viscosity <= MAX_DRAG_FACTOR + 1e-12
    )


def _speeds(rng: np.random.Generator, height: float) -> tuple[float, float]:
    sagittal = round(float(rng.uniform(RANDOM_SPEED_RANGE[0], max_sagittal_speed(height))), 3)
    bound = coronal_bound(height)
    return sagittal, round(float(rng.uniform(-bound, bound)), 3)


def _liquid(rng: np.random.Generator) -> tuple[float, float]:
    # Rejection from the rectangle keeps the draw uniform over the allowed region.
    while True:
        density = round(float(rng.uniform(*DENSITY_RANGE)), 1)
        viscosity = round(float(rng.uniform(*VISCOSITY_RANGE)), 3)
        if density / 1000.0 * viscosity <= MAX_DRAG_FACTOR:
            return density, viscosity


def sample_condition(rng_seed: int, index: int, duration: float = RANDOM_DURATION) -> dict:
    """Condition ``index`` of the random stream ``rng_seed``: the water height uniform over the
    domain's depths, then the speeds uniform over what that height allows, the liquid uniform over
    the (density, viscosity) region under the drag-factor bound, a start seed, and at most one
    event at a uniform time in [EVENT_EARLIEST, duration - EVENT_MARGIN]. Each index has its own generator, so a
    larger N extends a smaller sweep with the same first runs (and the same cache entries)."""
    rng = np.random.default_rng([rng_seed, index])
    height = round(float(rng.uniform(0.0, MAX_HEIGHT)), 3)
    sagittal, coronal = _speeds(rng, height)
    density, viscosity = _liquid(rng)
    seed = int(rng.integers(0, 2**31 - 1))
    kind = EVENT_KINDS[int(rng.integers(len(EVENT_KINDS)))]
    event: dict = {"kind": kind}
    if kind != "none":
        event["time"] = round(float(rng.uniform(EVENT_EARLIEST, max(EVENT_EARLIEST, duration - EVENT_MARGIN))), 2)
    if kind == "speed":
        event["sagittal_speed"], event["coronal_speed"] = _speeds(rng, height)
    elif kind == "liquid":
        event["density"], event["viscosity"] = _liquid(rng)
    elif kind == "height":
        fast = sagittal > RANDOM_SPEED_RANGE[1] or abs(coronal) > CORONAL_BOUND
        high = min(MAX_HEIGHT, height + MAX_HEIGHT_CHANGE, SHALLOW_HEIGHT if fast else MAX_HEIGHT)
        event["height"] = round(float(rng.uniform(max(0.0, height - MAX_HEIGHT_CHANGE), high)), 3)
    elif kind == "ball":
        event["speed"] = round(float(rng.uniform(*BALL_SPEED_RANGE)), 2)
        event["direction"] = PUSH_DIRECTIONS[int(rng.integers(len(PUSH_DIRECTIONS)))]
    return {"index": index, "height": height, "sagittal": sagittal, "coronal": coronal, "density": density, "viscosity": viscosity, "seed": seed, "event": event}


def random_cell(condition: dict, diagram: str, duration: float = RANDOM_DURATION) -> Cell:
    """The run of one random condition: the diagram's own start and targets from t = 0, the
    liquid from t = 0, and the event as a target schedule, a liquid schedule or a push."""
    event = condition["event"]
    target = f"sagittal_speed: {condition['sagittal']}, coronal_speed: {condition['coronal']}"
    if event["kind"] == "speed":
        target += f", schedule: [{{time: {event['time']}, sagittal_speed: {event['sagittal_speed']}, coronal_speed: {event['coronal_speed']}}}]"
    liquid = f"height: {condition['height']}, profile: [], density: {condition['density']}, viscosity: {condition['viscosity']}"
    if event["kind"] == "liquid":
        liquid += f", schedule: [{{time: {event['time']}, density: {event['density']}, viscosity: {event['viscosity']}}}]"
    elif event["kind"] == "height":
        liquid += f", schedule: [{{time: {event['time']}, height: {event['height']}}}]"
    env_overlays = [f"liquid: {{{liquid}}}"]
    if event["kind"] == "ball":
        env_overlays.append(f"pushes: [{{time: {event['time']}, mass: {BALL_MASS}, speed: {event['speed']}, direction: {event['direction']}}}]")
    labels = [(k, condition[k]) for k in ("index", "height", "sagittal", "coronal", "density", "viscosity")]
    labels += [(f"event_{k}", v) for k, v in event.items()]
    return Cell("random", diagram, "dry", condition["seed"], duration, (f"target: {{{target}}}",), tuple(env_overlays), tuple(labels))


def make_random_cells(diagram: str, count: int, rng_seed: int, duration: float = RANDOM_DURATION) -> list[Cell]:
    """The first ``count`` runs of the random stream ``rng_seed``."""
    return [random_cell(sample_condition(rng_seed, i, duration), diagram, duration) for i in range(count)]


def random_run_passes(metrics: dict) -> bool:
    """No fall or divergence, and: with a ball, back within RECOVERY_TOLERANCE before the end
    (step means, or a 0.5 s moving average where no gait phase is logged); otherwise the
    second-half sagittal and coronal errors against the targets in force within ``speed_tolerance``."""
    if metrics.get("status") != "ok":
        return False
    if metrics.get("pushes"):
        return all(p.get("steps_to_recover") is not None or p.get("time_to_recover") is not None for p in metrics["pushes"])
    for error_key, target_key in (("sagittal_speed_error", "target_sagittal_speed"), ("coronal_speed_error", "target_coronal_speed")):
        error = metrics.get(error_key)
        if error is None or not error <= speed_tolerance(metrics.get(target_key) or 0.0):
            return False
    return True


def wilson_interval(passed: int, runs: int, z: float = WILSON_Z) -> tuple[float, float]:
    """Wilson score interval of a pass rate (95 % by default); (0, 1) without runs."""
    if runs <= 0:
        return 0.0, 1.0
    p = passed / runs
    denominator = 1.0 + z * z / runs
    centre = (p + z * z / (2 * runs)) / denominator
    half = z / denominator * math.sqrt(p * (1.0 - p) / runs + z * z / (4 * runs * runs))
    # At 0 or all passes the outer bound is exactly 0 or 1 (the closed form, not its rounding).
    low = 0.0 if passed == 0 else max(0.0, centre - half)
    high = 1.0 if passed == runs else min(1.0, centre + half)
    return low, high


SINGULAR_REASON = re.compile(r"ball joint (\w+) reached pitch")


def failure_cause(metrics: dict) -> str:
    """Short cause of a failed run: the fall's reason, the singular joint, the solver's failure,
    or which criterion a run that stood missed."""
    status, reason = metrics.get("status"), metrics.get("reason") or ""
    if status == "fell":
        touched = re.match(r"(\w+) touched the ground", reason)
        return f"fell: {touched.group(1)} touched the ground" if touched else "fell: pelvis low"
    if status == "diverged":
        singular = SINGULAR_REASON.search(reason)
        return f"diverged: {singular.group(1)} at its singular pitch" if singular else "diverged: simulation failed"
    if status == "launched":  # the reason's heights differ from run to run; the cause is which test ended it
        return "launched: both feet off the floor" if reason.startswith("both feet") else "launched: pelvis high"
    if status != "ok":
        return f"{status}: {reason.split(':')[0]}" if reason else str(status)
    if metrics.get("pushes"):
        return "stood: not back within 0.05 m/s after the ball"
    missed = [name for name in ("sagittal", "coronal") if not (metrics.get(f"{name}_speed_error") or math.inf) <= 0.05]
    return f"stood: {' and '.join(missed) or 'speed'} error above 0.05 m/s"


def summarize_random(results: list[dict]) -> dict:
    """Pass rate with its Wilson 95 % interval, pass rates per event kind, and the failures grouped
    by cause with their run indices, end times and events. Judged again from each run's metrics."""
    runs = len(results)
    verdicts = [random_run_passes(r["metrics"]) for r in results]
    passed = sum(verdicts)
    low, high = wilson_interval(passed, runs)
    by_event: dict[str, list[bool]] = {}
    groups: dict[str, list[dict]] = {}
    for r, ok in zip(results, verdicts, strict=True):
        labels = dict(r["cell"]["labels"])
        by_event.setdefault(str(labels.get("event_kind")), []).append(ok)
        if ok:
            continue
        m = r["metrics"]
        event_time = labels.get("event_time")
        end = m.get("fall_time")
        groups.setdefault(failure_cause(m), []).append(
            {
                "index": labels.get("index"),
                "time": end,
                "event": labels.get("event_kind"),
                "after_event": None if end is None or event_time is None else bool(end >= float(event_time)),
                "height": labels.get("height"),
                "sagittal": labels.get("sagittal"),
                "reason": m.get("reason"),
            }
        )
    failures = [{"cause": cause, "count": len(rows), "runs": rows} for cause, rows in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0]))]
    return {
        "runs": runs,
        "passed": passed,
        "pass_rate": passed / runs if runs else None,
        "pass_rate_95": [low, high],
        "by_event": {kind: {"runs": len(v), "passed": sum(v)} for kind, v in sorted(by_event.items())},
        "failures": failures,
    }
