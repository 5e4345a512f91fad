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
import dataclasses
import hashlib
import json
import os
import time
import traceback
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


def run_envelope(cells: list[Cell], cache_dir: Path, workers: int | None = None, progress: bool = True, fingerprint: str | None = None) -> list[dict]:
    cache_dir = Path(cache_dir) / (fingerprint or code_fingerprint())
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
        from hydrowalk.process_pool import process_pool

        with process_pool(workers) as pool:
            futures = {pool.submit(run_cell, c): c for c in todo}
            for future in concurrent.futures.as_completed(futures):
                out = future.result()
                tmp = cache_dir / f"{out['key']}.json.tmp"
                tmp.write_text(json.dumps(out))
                os.replace(tmp, cache_dir / f"{out['key']}.json")
                results[out["key"]] = out
                if bar is not None:
                    bar.update(1)
    if bar is not None:
        bar.close()
    return [results[c.key()] for c in cells]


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
