"""``hydrowalk bench``: real-time factors and per-block costs, written to JSON and markdown.

Configurations (each at dt 5e-4 and 1e-3, real-time factor = median of ``repeats`` runs):
- ``bare``: the plant with the same model and contact, standing PD only — the ceiling;
- ``liquid``: the same plus ``LiquidForces``, at water heights 0, 0.5, 1.0 m;
- ``full``: the walking stack (``paper``, else ``coros2010``, when shipped) at those heights;
- ``full_held``: the same stack with its liquid held for the controller's tick
  (``LiquidForces.update_period`` 1e-3) at dt 5e-4 in water (at dt 1e-3 it is ``full``).
The headline is the ratio of the full stack's wall time to the bare plant's. Beside it, the same
ratio of the process's CPU time over the simulated loop: on a machine shared with other work a
run waits for a free core now and then, which lengthens its wall time but not its CPU time.

The configurations of one time step run interleaved: all are built, then each is advanced by
``CHUNK`` of simulated time in turn (the order rotating every chunk) until all reach the
duration, each chunk timed on its own. A change of the machine's load during the bench then
falls on every configuration alike instead of on whichever ran at that moment, so the ratios
hold under load where the real-time factors do not.
"""

import dataclasses
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np
from pydrake.systems.analysis import Simulator

from hydrowalk.builder import BuiltDiagram, build_diagram
from hydrowalk.environment import Environment
from hydrowalk.liquid.medium import Liquid
from hydrowalk.runner import drake_version, simulator_at_start
from hydrowalk.scenario import list_resources, load_scenario

HEIGHTS = (0.0, 0.5, 1.0)
TIME_STEPS = (5e-4, 1e-3)
HELD_LIQUID = "blocks: {liquid: !LiquidForces {update_period: 0.001}}"
"""Overlay of ``full_held``: the walking stack's liquid held for one controller tick."""
CHUNK = 0.25
"""Simulated time [s] each configuration advances in its turn."""


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _environment(height: float) -> Environment:
    return Environment(name=f"water_{height}" if height > 0 else "dry", liquid=Liquid(height=height))


PLANT_STEP_OUTPUTS = ("liquid_generalized_force",)
"""Outputs a plant step reads from a block: a block with one also gets the cost of these alone,
as ``<slot> (plant step)``."""


def block_costs(built, context, repeats: int = 200) -> dict[str, float]:
    """Median microseconds to evaluate each block's outputs once its inputs are computed, at the
    state of ``context`` (and of the ``body_kinematics`` converter, which the blocks share); for a
    block with outputs in ``PLANT_STEP_OUTPUTS``, also those alone."""
    plant = built.plant
    pc = plant.GetMyMutableContextFromRoot(context)
    x = plant.GetPositionsAndVelocities(pc).copy()
    costs = {}
    systems = dict(built.blocks)
    if built.diagram.HasSubsystemNamed("body_kinematics"):  # the plant's poses and velocities as one vector
        systems["body_kinematics"] = built.diagram.GetSubsystemByName("body_kinematics")
    for slot, system in systems.items():
        sc = system.GetMyContextFromRoot(context)
        inputs = [system.get_input_port(i) for i in range(system.num_input_ports())]
        outputs = [system.get_output_port(i) for i in range(system.num_output_ports())]
        costs[slot] = _evaluation_cost(plant, pc, x, sc, inputs, outputs, repeats)
        step_outputs = [port for port in outputs if port.get_name() in PLANT_STEP_OUTPUTS]
        if step_outputs:
            costs[f"{slot} (plant step)"] = _evaluation_cost(plant, pc, x, sc, inputs, step_outputs, repeats)
    return costs


def _evaluation_cost(plant, pc, x: np.ndarray, sc, inputs: list, outputs: list, repeats: int) -> float:
    samples = []
    for _ in range(repeats):
        plant.SetPositionsAndVelocities(pc, x)  # invalidates every state-dependent cache
        for port in inputs:
            if port.HasValue(sc):
                port.Eval(sc)
        t0 = time.perf_counter()
        for port in outputs:
            port.Eval(sc)
        samples.append(time.perf_counter() - t0)
    return 1e6 * float(np.median(samples))


@dataclasses.dataclass
class _Cell:
    """One configuration: what to build and, once run, its timing."""

    config: str
    diagram: str
    height: float
    dt: float
    extra: list[str]
    factors: list[float] = dataclasses.field(default_factory=list)
    cpu_factors: list[float] = dataclasses.field(default_factory=list)
    sim_time: float = 0.0
    status: str = "ok"
    built: BuiltDiagram | None = None
    simulator: Simulator | None = None


@dataclasses.dataclass
class _Run:
    cell: _Cell
    built: BuiltDiagram
    simulator: Simulator
    wall: float = 0.0
    cpu: float = 0.0
    status: str = "ok"
    done: bool = False


def _start(cell: _Cell, duration: float) -> _Run:
    scenario = load_scenario(cell.diagram, [f"duration: {duration}", f"plant: {{time_step: {cell.dt}}}", *cell.extra])
    built = build_diagram(scenario, _environment(cell.height))
    return _Run(cell, built, simulator_at_start(built, scenario))


def _advance(run: _Run, until: float) -> None:
    wall, cpu = time.perf_counter(), time.process_time()
    try:
        status = run.simulator.AdvanceTo(until)
        ended = status.reason() == status.ReturnReason.kReachedTerminationCondition
    except RuntimeError:
        run.status, ended = "diverged", True
    run.wall += time.perf_counter() - wall
    run.cpu += time.process_time() - cpu
    if ended:
        run.done = True
        if run.status == "ok":
            run.status = run.built.telemetry.status.status


def run_interleaved(cells: list[_Cell], duration: float) -> None:
    """One timed run of every cell, advanced ``CHUNK`` by ``CHUNK`` in rotating order."""
    runs = [_start(cell, duration) for cell in cells]
    until, turn = 0.0, 0
    while until < duration - 1e-9:
        until = min(until + CHUNK, duration)
        for run in runs[turn:] + runs[:turn]:
            if not run.done:
                _advance(run, until)
        turn = (turn + 1) % len(runs)
    for run in runs:
        sim_time = run.simulator.get_context().get_time()
        run.cell.factors.append(sim_time / run.wall if run.wall > 0 else 0.0)
        run.cell.cpu_factors.append(sim_time / run.cpu if run.cpu > 0 else 0.0)
        run.cell.sim_time, run.cell.status, run.cell.built, run.cell.simulator = sim_time, run.status, run.built, run.simulator


def _entry(cell: _Cell, repeats: int) -> dict:
    entry = {
        "config": cell.config,
        "diagram": cell.diagram,
        "water_height": cell.height,
        "time_step": cell.dt,
        "sim_time": cell.sim_time,
        "status": cell.status,
        "real_time_factor": statistics.median(cell.factors),
        "real_time_factors": cell.factors,
        "cpu_real_time_factor": statistics.median(cell.cpu_factors),
        "cpu_real_time_factors": cell.cpu_factors,
    }
    if cell.built is not None and cell.simulator is not None and cell.built.blocks:
        # At the state the timed run ended in: mid-walk, with the contacts and the wet bodies of a walk.
        entry["block_us"] = block_costs(cell.built, cell.simulator.get_mutable_context(), repeats=50 if repeats == 1 else 200)
    return entry


def load_average() -> list[float] | None:
    """The machine's 1, 5 and 15 minute load averages (None where the OS has none)."""
    try:
        return [round(x, 2) for x in os.getloadavg()]
    except (AttributeError, OSError):
        return None


def run_performance_bench(quick: bool = False) -> dict:
    from hydrowalk.bench.envelope import source_commit

    commit = source_commit()  # of the code as it was when the bench started
    load_before = load_average()
    repeats = 1 if quick else 3
    duration = 2.0 if quick else 6.0
    walking = [d for d in ("paper", "coros2010") if d in {p.stem for p in list_resources("diagrams")}]
    rows = []
    for dt in TIME_STEPS:
        cells = [_Cell("bare", "standing", 0.0, dt, [])]
        cells += [_Cell("liquid", "stand_in_water", h, dt, []) for h in HEIGHTS]
        if walking:
            cells += [_Cell("full", walking[0], h, dt, []) for h in HEIGHTS]
            if dt < 1e-3:
                cells += [_Cell("full_held", walking[0], h, dt, [HELD_LIQUID]) for h in HEIGHTS[1:]]
        for _ in range(repeats):
            run_interleaved(cells, duration)
        rows += [_entry(cell, repeats) for cell in cells]
    headline, cpu_headline = {}, {}
    for dt in TIME_STEPS:
        bare = next(r for r in rows if r["config"] == "bare" and r["time_step"] == dt)
        for r in rows:
            key = f"{r['config']}_h{r['water_height']}_dt{dt}"
            if r["time_step"] == dt and r["config"] != "bare" and r["real_time_factor"]:
                headline[key] = bare["real_time_factor"] / r["real_time_factor"]
            if r["time_step"] == dt and r["config"] != "bare" and r["cpu_real_time_factor"]:
                cpu_headline[key] = bare["cpu_real_time_factor"] / r["cpu_real_time_factor"]
    return {
        "suite": "performance",
        "cpu": cpu_model(),
        "python": platform.python_version(),
        "drake": drake_version(),
        "quick": quick,
        "commit": commit,
        "load_average": {"before": load_before, "after": load_average()},
        "walking_diagram": walking[0] if walking else None,
        "rows": rows,
        "wall_time_ratio_to_bare": headline,
        "cpu_time_ratio_to_bare": cpu_headline,
    }


def markdown_table(result: dict) -> str:
    lines = [
        f"CPU: {result['cpu']}; Python {result['python']}; drake {result['drake']}; quick={result['quick']}",
        "",
        "| config | diagram | water [m] | dt [s] | real-time factor | wall time / bare | CPU time / bare | status | slowest blocks [µs/eval] |",
        "|---|---|---:|---:|---:|---:|---:|---|---|",
    ]
    for r in result["rows"]:
        key = f"{r['config']}_h{r['water_height']}_dt{r['time_step']}"
        ratio = result["wall_time_ratio_to_bare"].get(key)
        cpu_ratio = result.get("cpu_time_ratio_to_bare", {}).get(key)
        blocks = sorted(r.get("block_us", {}).items(), key=lambda kv: -kv[1])[:3]
        lines.append(
            f"| {r['config']} | {r['diagram']} | {r['water_height']} | {r['time_step']:g} | {r['real_time_factor']:.2f}× | "
            f"{'' if ratio is None else f'{ratio:.2f}'} | {'' if cpu_ratio is None else f'{cpu_ratio:.2f}'} | {r['status']} | "
            f"{', '.join(f'{k} {v:.0f}' for k, v in blocks)} |"
        )
    load = result.get("load_average") or {}
    if load:
        lines.insert(1, f"Load average (1, 5, 15 min) before: {load.get('before')}, after: {load.get('after')} on {os.cpu_count()} CPUs")
    blocks = sorted({b for r in result["rows"] for b in r.get("block_us", {})})
    costed = [r for r in result["rows"] if r.get("block_us")]
    if costed:
        lines += ["", "Per-block cost [µs per evaluation of all its outputs, inputs already computed, at the state the run ended in]:", ""]
        lines.append("| block | " + " | ".join(f"{r['config']} {r['water_height']} m dt {r['time_step']:g}" for r in costed) + " |")
        lines.append("|---|" + "---:|" * len(costed))
        for b in blocks:
            cells = [f"{r['block_us'][b]:.0f}" if b in r["block_us"] else "" for r in costed]
            lines.append(f"| {b} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
