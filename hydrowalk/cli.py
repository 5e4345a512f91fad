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

    live = sub.add_parser("live", help="drive a diagram from the browser: speed, water, density, viscosity, balls (docs/LIVE.md)")
    live.add_argument("diagram", nargs="?", default="paper", help="diagram file or name (default: paper)")
    live.add_argument("--environment", default="live_pool", help="environment file or name (default: live_pool, a long pool)")
    live.add_argument("--port", type=_count(1, 65535), help="Meshcat port (default: the first free one from 7000; the next free one if taken)")
    live.add_argument("--rate", type=_finite(0.0, 100.0), default=1.0, help="simulated seconds per real second; 0 = as fast as possible")
    live.add_argument("--duration", type=_finite(0.0, 1e7), help="stop after this much simulated time [s] (default: Stop or Ctrl-C)")
    live.add_argument("--log", metavar="FILE.jsonl", help="write one JSON line per gait step")

    graph = sub.add_parser("graph", help="draw a diagram's block wiring (SVG/PNG with Graphviz, else DOT)")
    graph.add_argument("diagram")
    graph.add_argument("--out", default="out/diagram.svg", help="output file: .svg, .png or .dot")
    graph.add_argument("--environment")

    blocks = sub.add_parser("blocks", help="list the block tags a diagram file can use, with their fields; or show one diagram resolved")
    blocks.add_argument("diagram", nargs="?", help="show this diagram with its base chain resolved and every block setting spelled out")

    example = sub.add_parser("example", help="run a pool example: models hydrowalk did not build, in its liquid")
    example.add_argument("example", help="example file (hydrowalk/examples/*.yaml) or its name, e.g. floating_hulls")
    example.add_argument("--duration", type=float, help="simulated time [s] (default: the file's)")
    example.add_argument("--metrics", type=Path, help="write the report (JSON) here")
    example.add_argument("--quiet", action="store_true", help="print nothing but errors")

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
    env.add_argument("--duration", type=_finite(0.01, 600.0), help="simulated time per cell [s] (default 30, 60 with --random)")
    env.add_argument(
        "--random",
        type=_count(1, 10**6),
        metavar="N",
        help="N runs drawn uniformly from the paper's domain (speeds, depth, liquid, one event) instead of the grid",
    )
    env.add_argument("--rng-seed", type=_count(0, 2**31 - 1), default=0, help="seed of the --random draws (default 0)")
    env.add_argument("--dask", metavar="tcp://HOST:PORT", help="run the cells on this Dask scheduler instead of local processes")
    env.add_argument("--quick", action="store_true", help="a small subset (sagittal 0.3/0.6/0.9 m/s in 0 and 0.5 m)")
    env.add_argument("--workers", type=_count(1, 1024), help="parallel workers (default: all cores)")
    env.add_argument("--max-cells", type=_count(1, 10**6), help="only the first N cells (smoke runs)")
    env.add_argument(
        "--indices",
        type=_count(0, 10**6 - 1),
        nargs="+",
        metavar="I",
        help="with --random: only these runs of the stream (each run's draw depends only on the rng seed and its index)",
    )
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
    if args.out is None and not args.score:
        raise ConfigError("hydrowalk optimize: --out: required (the reference file to write), unless --score")
    if args.out is not None and not args.score:
        from hydrowalk.optimize.cmaes import CHECKPOINT
        from hydrowalk.outputs import output_path

        out = output_path(args.out, "--out", (".yaml",), ".yaml")
        _announce(out, args.out, "--out")
        args.out = str(out)
        work = Path(args.work_dir or out.parent / "logs" / out.stem)
        if args.resume and not (work / CHECKPOINT).is_file():
            raise ConfigError(f"--resume: no checkpoint {work / CHECKPOINT}; run without --resume to start afresh, or give the run's --work-dir")
        output_path(str(work / "result.json"), "--work-dir", (".json",))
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
    from hydrowalk.outputs import output_path, write_atomic
    from hydrowalk.scenario import resolve_resource

    if args.dask and not args.dask.startswith(("tcp://", "tls://", "inproc://", "ucx://")):
        raise ConfigError(f"--dask: {args.dask!r} is not a scheduler address; expected tcp://HOST:PORT")
    if args.random:
        return _random_envelope(args)
    if args.indices:
        print("hydrowalk envelope: --indices needs --random N (it picks runs of the random stream)", file=sys.stderr)
        return EXIT_BAD_INPUT
    args.duration = args.duration or 30.0
    for name in filter(None, [args.diagram, args.baseline]):
        resolve_resource(name, "diagrams")
    default_name = "envelope_partial.json" if args.max_cells or args.sweeps else "envelope_quick.json" if args.quick else "envelope.json"
    out = output_path(args.out if args.out is not None else str(Path("bench/results") / default_name), "--out", (".json",), ".json")
    _announce(out, args.out, "--out")
    cells = make_cells(args.diagram, args.baseline or None, tuple(args.seeds), args.duration, args.quick)
    if args.sweeps:
        cells = [c for c in cells if c.sweep in args.sweeps]
    if args.max_cells:
        cells = cells[: args.max_cells]
    t0 = time.perf_counter()
    results = run_envelope(cells, Path(args.cache), args.workers, dask_address=args.dask)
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
    write_atomic(out, json.dumps(summary, indent=1) + "\n")
    passed = sum(row["seeds_passed"] for row in summary["rows"])  # judged by today's rule, cached cells too
    print(f"{passed}/{len(results)} cells passed; wrote {out}", file=sys.stderr)
    return EXIT_OK


def _random_envelope(args: argparse.Namespace) -> int:
    from hydrowalk.bench.envelope import RANDOM_DURATION, code_fingerprint, make_random_cells, run_envelope, source_commit, summarize_random
    from hydrowalk.scenario import resolve_resource

    resolve_resource(args.diagram, "diagrams")
    duration = args.duration or RANDOM_DURATION
    cells = make_random_cells(args.diagram, args.random, args.rng_seed, duration)
    if args.indices:
        if max(args.indices) >= args.random:
            print(f"hydrowalk envelope: --indices {max(args.indices)}; allowed: 0 to {args.random - 1} (below --random)", file=sys.stderr)
            return EXIT_BAD_INPUT
        cells = [cells[i] for i in sorted(set(args.indices))]
    if args.max_cells:
        cells = cells[: args.max_cells]
    t0 = time.perf_counter()
    results = run_envelope(cells, Path(args.cache), args.workers, dask_address=args.dask)
    summary = {
        "random": summarize_random(results),
        "diagram": args.diagram,
        "rng_seed": args.rng_seed,
        "duration": duration,
        "cells": len(cells),
        "workers": args.workers,
        "dask": args.dask,
        "wall_time": time.perf_counter() - t0,
        "cell_wall_time": sum(r.get("cell_wall_time", 0.0) for r in results),
        "code_fingerprint": code_fingerprint(),
        "commit": source_commit(),
        "results": results,
    }
    picked = "_runs_" + "_".join(str(i) for i in sorted(set(args.indices))) if args.indices else ""
    out = Path(args.out or Path("bench/results") / f"envelope_random_{args.random}_s{args.rng_seed}{picked}.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(summary, indent=1) + "\n")
    r = summary["random"]
    low, high = r["pass_rate_95"]
    print(f"{r['passed']}/{r['runs']} random runs passed ({100 * r['pass_rate']:.1f} %, 95 % interval {100 * low:.1f}-{100 * high:.1f} %); wrote {out}", file=sys.stderr)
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


METRICS_SUFFIXES, RECORD_SUFFIXES, PLOT_SUFFIXES = (".json",), (".html",), (".png", ".svg", ".pdf")


def _announce(path: Path, given: str | None, flag: str) -> None:
    if given is not None and str(path) != given:
        print(f"{flag}: writing {path} (the suffix decides the format)", file=sys.stderr)


def cmd_run(args: argparse.Namespace) -> int:
    from hydrowalk.outputs import output_path, write_atomic
    from hydrowalk.runner import run_scenario

    # Every output is checked before anything is built: a run that cannot write fails now, not after the simulation.
    outputs = {}
    for flag, given, suffixes in (
        ("--metrics", args.metrics, METRICS_SUFFIXES),
        ("--record", args.record, RECORD_SUFFIXES),
        ("--plot", args.plot, PLOT_SUFFIXES),
    ):
        if given is not None:
            outputs[flag] = output_path(given, flag, suffixes, suffixes[0])
            _announce(outputs[flag], given, flag)
    if len(set(outputs.values())) < len(outputs):
        raise ConfigError(f"{', '.join(outputs)}: two outputs name the same file; give each its own")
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
    try:
        if "--metrics" in outputs:
            written.append(write_atomic(outputs["--metrics"], json.dumps(metrics, indent=2) + "\n"))
        if "--plot" in outputs:
            from hydrowalk.viz.plot import plot_run

            written.append(plot_run(result.logs, scenario, metrics, outputs["--plot"]))
        if "--record" in outputs and meshcat is not None:
            written.append(write_atomic(outputs["--record"], meshcat.StaticHtml()))
    except OSError as e:
        failed = Path(e.filename) if getattr(e, "filename", None) else None
        where = f" in {failed.parent}" if failed else ""
        print(f"hydrowalk: error: cannot write the outputs{where} ({e.strerror or e}); files already there are left as they were", file=sys.stderr)
        for path in written:
            print(f"wrote {path}", file=sys.stderr)
        return EXIT_ERROR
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


def cmd_live(args: argparse.Namespace) -> int:
    from hydrowalk.live.simulation import serve

    scenario, environment = _load(args)
    return serve(scenario, environment, args.port, args.rate, args.duration, args.log)


def cmd_graph(args: argparse.Namespace) -> int:
    from hydrowalk.builder import build_diagram
    from hydrowalk.outputs import output_path, write_atomic

    out = output_path(args.out, "--out", (".svg", ".png", ".dot"), ".svg")
    _announce(out, args.out, "--out")
    fmt = out.suffix.lstrip(".").lower()
    if fmt != "dot" and not shutil.which("dot"):
        out = output_path(str(out.with_suffix(".dot")), "--out", (".dot",))
        print(f"graphviz 'dot' not found (apt-get install graphviz): writing DOT to {out} instead", file=sys.stderr)
        fmt = "dot"
    scenario, environment = _load(args)
    built = build_diagram(scenario, environment)
    dot = built.diagram.GetGraphvizString(max_depth=1)
    if fmt != "dot":
        rendered = subprocess.run(["dot", f"-T{fmt}"], input=dot.encode(), capture_output=True, check=True).stdout
        write_atomic(out, rendered)
    else:
        write_atomic(out, dot)
    print(f"wrote {out}", file=sys.stderr)
    return EXIT_OK


def cmd_example(args: argparse.Namespace) -> int:
    import numpy as np

    from hydrowalk.examples.pool_example import build_pool_example, load_pool_example, run_pool_example

    example, path = load_pool_example(args.example)
    if args.duration is not None:
        if not (math.isfinite(args.duration) and args.duration > 0):
            raise ConfigError(f"--duration: {args.duration!r} must be a number > 0")
        example.duration = args.duration
    report = run_pool_example(build_pool_example(example, path))
    if args.metrics:
        args.metrics.parent.mkdir(parents=True, exist_ok=True)
        args.metrics.write_text(json.dumps(report) + "\n")
    if not args.quiet:
        for name, model in report["models"].items():
            x, y, z = model["position"]
            roll, pitch, _ = model["rpy"]
            print(f"{name}: at ({x:.3f}, {y:.3f}, {z:.3f}) m, roll {math.degrees(roll):.1f} deg, pitch {math.degrees(pitch):.1f} deg")
        print(
            f"{report['example']}: {report['status']} after {report['sim_time']:.2f} s; buoyancy {report['total_buoyancy']:.1f} N, "
            f"drag {np.linalg.norm(report['total_drag']):.2f} N, floor load {report['ground_normal_force']:.1f} N"
        )
    return 0 if report["status"] == "ok" else EXIT_FELL


def cmd_blocks(args: argparse.Namespace) -> int:
    import dataclasses

    from hydrowalk.registry import REGISTRY

    if args.diagram:
        from hydrowalk.scenario import load_scenario, scenario_to_yaml

        print(scenario_to_yaml(load_scenario(args.diagram)), end="")
        return EXIT_OK
    for tag in REGISTRY.tags():
        bt = REGISTRY.get(tag)
        print(f"!{tag}  ({bt.config_type.__module__})  {bt.summary}")
        for f in dataclasses.fields(bt.config_type):
            default = f.default if f.default is not dataclasses.MISSING else f.default_factory()  # type: ignore[misc]
            print(f"    {f.name}: {default!r}")
    return EXIT_OK


def cmd_bench(args: argparse.Namespace) -> int:
    from hydrowalk.outputs import output_path, write_atomic

    out = output_path(args.out if args.out is not None else f"bench/results/{args.suite}.json", "--out", (".json",), ".json")
    _announce(out, args.out, "--out")
    if args.suite == "liquid":
        from hydrowalk.bench.liquid import run_liquid_bench

        result = run_liquid_bench(quick=args.quick)
    else:
        from hydrowalk.bench.performance import markdown_table, run_performance_bench

        table = output_path(str(out.with_suffix(".md")), "--out (its table)", (".md",))
        result = run_performance_bench(quick=args.quick)
        write_atomic(table, markdown_table(result))
    write_atomic(out, json.dumps(result, indent=2) + "\n")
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
        "live": cmd_live,
        "graph": cmd_graph,
        "blocks": cmd_blocks,
        "example": cmd_example,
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
    except KeyboardInterrupt:
        print(f"hydrowalk: interrupted (Ctrl-C) during '{args.command}'", file=sys.stderr)
        return EXIT_INTERRUPTED


if __name__ == "__main__":
    raise SystemExit(main())
