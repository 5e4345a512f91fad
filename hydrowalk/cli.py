"""The ``hydrowalk`` command line."""

import argparse
import json
import math
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

from hydrowalk.bench.envelope import SWEEP_NAMES
from hydrowalk.errors import ConfigError

EXIT_OK, EXIT_ERROR, EXIT_BAD_INPUT, EXIT_FELL, EXIT_INTERRUPTED = 0, 1, 2, 3, 130


def _finite(low: float = -math.inf, high: float = math.inf):
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if math.isnan(value) or math.isinf(value) or not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{text} must be a finite number in [{low}, {high}]")
        return value

    return parse


def _count(low: int, high: int):
    """argparse type: an integer in [low, high] (worker, cell and seed counts)."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{text} must be an integer in [{low}, {high}]")
        return value

    return parse


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2
        command = self.prog.split()[1:]
        print(f"hydrowalk: error: {message} (see 'hydrowalk {' '.join([*command, '--help'])}')", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="hydrowalk", description="Walking through water on Drake: run, inspect and benchmark diagrams.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    run = sub.add_parser("run", help="simulate a diagram file and write metrics, plots and replays")
    run.add_argument("diagram", help="diagram file (diagrams/*.yaml) or its name, e.g. paper")
    run.add_argument("--environment", help="environment file or name (default: the diagram's)")
    run.add_argument("--duration", type=_finite(0.0, 1e5), help="simulated time [s]")
    run.add_argument("--speed", type=_finite(-3.0, 3.0), help="target sagittal speed [m/s]")
    run.add_argument("--coronal-speed", type=_finite(-3.0, 3.0), help="target coronal speed, +left [m/s]")
    run.add_argument("--water-height", type=_finite(0.0, 3.0), help="constant water height above the floor [m] (replaces a profile)")
    run.add_argument("--density", type=_finite(0.0, 1e5), help="liquid density [kg/m^3]")
    run.add_argument("--viscosity", type=_finite(0.0, 1e3), help="viscosity factor mu (water 1)")
    run.add_argument("--seed", type=_count(0, 2**31 - 1), help="seed of the start-state perturbation")
    run.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="YAML",
        help="YAML overlay on the diagram file, e.g. 'target: {sagittal_speed: 0.7}' (repeatable)",
    )
    run.add_argument("--meshcat", action="store_true", help="live view in the browser; keeps serving after the run until Ctrl-C")
    run.add_argument("--record", metavar="FILE.html", help="write a self-contained Meshcat replay")
    run.add_argument("--plot", metavar="FILE.png", help="write a plot of speed, feet and liquid forces over time")
    run.add_argument("--metrics", metavar="FILE.json", help="write the metrics JSON (also printed to stdout)")
    run.add_argument("--quiet", action="store_true", help="no progress bar, no metrics on stdout")

    graph = sub.add_parser("graph", help="draw a diagram's block wiring (SVG/PNG with Graphviz, else DOT)")
    graph.add_argument("diagram")
    graph.add_argument("--out", default="out/diagram.svg", help="output file: .svg, .png or .dot")
    graph.add_argument("--environment")

    sub.add_parser("blocks", help="list the block tags a diagram file can use, with their fields")

    bench = sub.add_parser("bench", help="performance benchmarks written to JSON (not tests)")
    bench.add_argument(
        "--suite",
        choices=["performance", "liquid"],
        default="performance",
        help="performance: real-time factors against the bare plant; liquid: LiquidForces micro-benchmark",
    )
    bench.add_argument("--out", help="JSON output file (default bench/results/<suite>.json)")
    bench.add_argument("--quick", action="store_true", help="fewer repeats, for a smoke run")
    env = sub.add_parser("envelope", help="capability sweep against the paper's section 8.2 (parallel, cached, resumable)")
    env.add_argument("--diagram", default="paper", help="diagram to sweep (default: paper)")
    env.add_argument("--baseline", default="coros2010", help="baseline diagram for the pool-ramp ablation ('' for none)")
    env.add_argument("--seeds", type=_count(0, 2**31 - 1), nargs="+", default=[0, 1, 2], help="seeds per condition")
    env.add_argument("--duration", type=_finite(0.01, 600.0), default=30.0, help="simulated time per cell [s]")
    env.add_argument("--quick", action="store_true", help="a small subset (sagittal 0.3/0.6/0.9 m/s in 0 and 0.5 m)")
    env.add_argument("--workers", type=_count(1, 1024), help="parallel workers (default: all cores)")
    env.add_argument("--max-cells", type=_count(1, 10**6), help="only the first N cells (smoke runs)")
    env.add_argument(
        "--sweeps", nargs="+", choices=SWEEP_NAMES, help=f"only these sweeps ({', '.join(SWEEP_NAMES)}; default: all)"
    )
    env.add_argument("--cache", default="bench/envelope_cache", help="folder of finished cells (delete to recompute)")
    env.add_argument(
        "--out",
        help="summary JSON (default: bench/results/envelope.json for the full sweep, envelope_quick.json with --quick,"
        " envelope_partial.json with --max-cells or --sweeps, so a subset never replaces the full sweep's results)",
    )
    rep = sub.add_parser("report", help="write docs/RESULTS.md and its figures from bench/results/*.json")
    rep.add_argument("--results", default="bench/results", help="folder of performance.json and envelope.json")
    rep.add_argument("--docs", default="docs", help="where RESULTS.md and results/*.png go")

    opt = sub.add_parser("optimize", help="CMA-ES optimization of a reference gait with the paper's objective (eq. 2)")
    opt.add_argument("diagram", help="diagram whose walk is optimized (e.g. paper)")
    opt.add_argument("--speed", type=_finite(-3.0, 3.0), required=True, help="target sagittal speed [m/s]")
    opt.add_argument("--water-height", type=_finite(0.0, 3.0), required=True, help="constant water height [m]")
    opt.add_argument("--out", help="reference controller to write (best so far, every generation); required unless --score")
    opt.add_argument("--config", help="optimization config YAML (schema: hydrowalk.optimize.gait_problem.OptimizationConfig)")
    opt.add_argument("--start", help="starting reference (name or path); default: the config's, else the diagram's first controller")
    opt.add_argument("--set", action="append", default=[], metavar="YAML", help="overlay on the optimization config, e.g. 'cma: {seed: 3}'")
    opt.add_argument("--work-dir", help="checkpoint, logs and plot (default: controllers/logs/<out name>)")
    opt.add_argument("--resume", action="store_true", help="continue from the work dir's checkpoint")
    opt.add_argument("--workers", type=_count(1, 1024), help="process-pool workers (default: all cores)")
    opt.add_argument("--serial", action="store_true", help="evaluate in this process (debugging)")
    opt.add_argument("--score", action="store_true", help="only score the starting reference on eq. (2) (print JSON; writes nothing)")
    opt.add_argument("--dask", metavar="tcp://HOST:PORT", help="run the evaluations on a Dask scheduler")
    return parser


def cmd_optimize(args: argparse.Namespace) -> int:
    from hydrowalk.optimize.executors import make_executor
    from hydrowalk.optimize.run import load_config, optimize_gait, prepare, score

    config = load_config(args.config, args.set)
    if not args.out and not args.score:
        raise ConfigError("hydrowalk optimize: --out: required (the reference file to write), unless --score")
    run = prepare(args.diagram, args.speed, args.water_height, config, args.config or "--set", args.start or "")
    if args.score:
        print(json.dumps(score(run)))
        return EXIT_OK
    out = Path(args.out)
    work = Path(args.work_dir or out.parent / "logs" / out.stem)
    command = (
        shlex.join(["hydrowalk", *sys.argv[1:]])
        if sys.argv and sys.argv[0].endswith("hydrowalk")
        else f"hydrowalk optimize {args.diagram} --speed {args.speed} --water-height {args.water_height} --out {args.out}"
    )
    executor = make_executor("serial" if args.serial else "process", args.workers, args.dask)
    try:
        result = optimize_gait(run, out, work, executor, command, resume=args.resume)
    finally:
        executor.shutdown()
    print(
        f"best fitness {result.best_f:.6g} after {result.generations} generations ({result.evaluations} evaluations, {result.wall_time:.0f} s); wrote {out} and {work}",
        file=sys.stderr,
    )
    return EXIT_OK


def cmd_report(args: argparse.Namespace) -> int:
    from hydrowalk.bench.report import write_report

    out = write_report(Path(args.results), Path(args.docs))
    print(f"wrote {out}", file=sys.stderr)
    return EXIT_OK


def cmd_envelope(args: argparse.Namespace) -> int:
    from hydrowalk.bench.envelope import code_fingerprint, make_cells, run_envelope, source_commit, summarize
    from hydrowalk.scenario import resolve_resource

    for name in filter(None, [args.diagram, args.baseline]):
        resolve_resource(name, "diagrams")
    cells = make_cells(args.diagram, args.baseline or None, tuple(args.seeds), args.duration, args.quick)
    if args.sweeps:
        cells = [c for c in cells if c.sweep in args.sweeps]
    if args.max_cells:
        cells = cells[: args.max_cells]
    t0 = time.perf_counter()
    results = run_envelope(cells, Path(args.cache), args.workers)
    summary = summarize(results)
    summary.update(
        {
            "diagram": args.diagram,
            "baseline": args.baseline,
            "seeds": args.seeds,
            "duration": args.duration,
            "quick": args.quick,
            "sweeps": args.sweeps or list(SWEEP_NAMES),
            "cells": len(cells),
            "wall_time": time.perf_counter() - t0,
            "code_fingerprint": code_fingerprint(),
            "commit": source_commit(),
        }
    )
    summary["results"] = results
    default_name = "envelope_partial.json" if args.max_cells or args.sweeps else "envelope_quick.json" if args.quick else "envelope.json"
    out = Path(args.out or Path("bench/results") / default_name)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(summary, indent=1) + "\n")
    passed = sum(row["seeds_passed"] for row in summary["rows"])  # judged by today's rule, cached cells too
    print(f"{passed}/{len(results)} cells passed; wrote {out}", file=sys.stderr)
    return EXIT_OK


def _load(args: argparse.Namespace):
    from hydrowalk.environment import load_environment
    from hydrowalk.scenario import load_scenario, resolve_resource

    overlays = list(getattr(args, "set", []) or [])
    if getattr(args, "duration", None) is not None:
        overlays.append(f"duration: {args.duration!r}")
    if getattr(args, "seed", None) is not None:
        overlays.append(f"seed: {args.seed}")
    if getattr(args, "speed", None) is not None:
        overlays.append(f"target: {{sagittal_speed: {args.speed!r}}}")
    if getattr(args, "coronal_speed", None) is not None:
        overlays.append(f"target: {{coronal_speed: {args.coronal_speed!r}}}")
    scenario = load_scenario(args.diagram, overlays)
    env_name = args.environment or scenario.environment
    relative = None if args.environment else Path(scenario.source)
    env_path = resolve_resource(env_name, "environments", relative)
    env_overlays = []
    changed = []
    if getattr(args, "water_height", None) is not None:
        env_overlays.append(f"liquid: {{height: {args.water_height!r}, profile: []}}")
        changed.append(f"water height {args.water_height:g} m")
    if getattr(args, "density", None) is not None:
        env_overlays.append(f"liquid: {{density: {args.density!r}}}")
        changed.append(f"density {args.density:g} kg/m^3")
    if getattr(args, "viscosity", None) is not None:
        env_overlays.append(f"liquid: {{viscosity: {args.viscosity!r}}}")
        changed.append(f"viscosity x{args.viscosity:g}")
    environment = load_environment(env_path, env_overlays)
    if changed:
        # metrics and plot titles name the environment; say what the command line changed in it
        environment.name = f"{environment.name} ({', '.join(changed)})"
    return scenario, environment


def cmd_run(args: argparse.Namespace) -> int:
    from hydrowalk.runner import run_scenario

    scenario, environment = _load(args)
    meshcat = None
    if args.meshcat or args.record:
        from pydrake.geometry import Meshcat

        meshcat = Meshcat()
        if args.meshcat:
            print(f"meshcat: {meshcat.web_url()}", file=sys.stderr, flush=True)
    result = run_scenario(scenario, environment, meshcat=meshcat, record=bool(args.record), progress=not args.quiet)
    metrics = result.metrics
    written = []
    if args.metrics:
        path = Path(args.metrics)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(metrics, indent=2) + "\n")
        written.append(path)
    if args.plot:
        from hydrowalk.viz.plot import plot_run

        written.append(plot_run(result.logs, scenario, metrics, args.plot))
    if args.record and meshcat is not None:
        path = Path(args.record)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(meshcat.StaticHtml())
        written.append(path)
    if not args.quiet:
        print(json.dumps(metrics, indent=2))
    for path in written:
        print(f"wrote {path}", file=sys.stderr)
    if metrics["status"] != "ok":
        print(f"hydrowalk: run ended early: {metrics['status']} at {metrics['fall_time']:.2f} s: {metrics['reason']}", file=sys.stderr)
    if args.meshcat:
        print(f"meshcat: still serving {meshcat.web_url()} (Ctrl-C to stop)", file=sys.stderr, flush=True)
        try:
            while True:
                time.sleep(1.0)
        except KeyboardInterrupt:
            pass
    if metrics["status"] == "interrupted":
        return EXIT_INTERRUPTED
    if metrics["status"] == "error":
        return EXIT_ERROR
    return EXIT_OK if metrics["status"] == "ok" else EXIT_FELL


def cmd_graph(args: argparse.Namespace) -> int:
    from hydrowalk.builder import build_diagram

    scenario, environment = _load(args)
    built = build_diagram(scenario, environment)
    dot = built.diagram.GetGraphvizString(max_depth=1)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fmt = out.suffix.lstrip(".").lower()
    if fmt not in ("svg", "png", "dot"):
        raise ConfigError(f"--out {args.out}: unknown format .{fmt}; allowed: .svg, .png, .dot")
    if fmt != "dot" and shutil.which("dot"):
        subprocess.run(["dot", f"-T{fmt}", "-o", str(out)], input=dot.encode(), check=True)
    else:
        if fmt != "dot":
            out = out.with_suffix(".dot")
            print("graphviz 'dot' not found (apt-get install graphviz): writing DOT instead", file=sys.stderr)
        out.write_text(dot)
    print(f"wrote {out}", file=sys.stderr)
    return EXIT_OK


def cmd_blocks(args: argparse.Namespace) -> int:
    import dataclasses

    from hydrowalk.registry import REGISTRY

    for tag in REGISTRY.tags():
        bt = REGISTRY.get(tag)
        print(f"!{tag}  ({bt.config_type.__module__})  {bt.summary}")
        for f in dataclasses.fields(bt.config_type):
            default = f.default if f.default is not dataclasses.MISSING else f.default_factory()  # type: ignore[misc]
            print(f"    {f.name}: {default!r}")
    return EXIT_OK


def cmd_bench(args: argparse.Namespace) -> int:
    out = Path(args.out or f"bench/results/{args.suite}.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    if args.suite == "liquid":
        from hydrowalk.bench.liquid import run_liquid_bench

        result = run_liquid_bench(quick=args.quick)
    else:
        from hydrowalk.bench.performance import markdown_table, run_performance_bench

        result = run_performance_bench(quick=args.quick)
        out.with_suffix(".md").write_text(markdown_table(result))
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))
    print(f"wrote {out}", file=sys.stderr)
    return EXIT_OK


class _DropKnownNoise:
    """Drake warns that the floor half-space is not used for deformable contact; hydrowalk has no deformables."""

    def filter(self, record) -> bool:
        return "half spaces are not currently supported for deformable contact" not in record.getMessage()


def main(argv: list[str] | None = None) -> int:
    import logging

    logging.getLogger("drake").addFilter(_DropKnownNoise())
    args = build_parser().parse_args(argv)
    handlers = {
        "run": cmd_run,
        "graph": cmd_graph,
        "blocks": cmd_blocks,
        "bench": cmd_bench,
        "envelope": cmd_envelope,
        "optimize": cmd_optimize,
        "report": cmd_report,
    }
    try:
        return handlers[args.command](args)
    except ConfigError as e:
        print(f"hydrowalk: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    raise SystemExit(main())
