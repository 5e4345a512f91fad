"""The weight share w = 1 - B / (M g) that ``!PdTracking`` reads, at the diagram's start pose, per water height.

    python tools/weight_share.py [--diagram paper] [--heights 0.2 0.3 ...] [--runs 17:18 17:53 ...] [--out FILE.json]

For each height (water, density as in the diagram's environment) and each random run ``S:I`` (rng
seed S, index I of ``hydrowalk envelope --random N --rng-seed S``, in its own liquid), it builds the
diagram, puts it at its start as ``hydrowalk run`` does, and reads the ``liquid`` block's
``buoyancy_force`` through the ``pd`` block's ``weight_share`` and ``twist_bound``.
"""

import argparse
import json
import logging
import math
from pathlib import Path

from random_run import command_run, random_run, started_simulation

from hydrowalk.bench.envelope import sample_condition
from hydrowalk.outputs import write_atomic


def start_share(scenario, environment) -> tuple[float, float]:
    """(w, the swing twist bound at w) at the start pose."""
    built, simulator = started_simulation(scenario, environment)
    root = simulator.get_mutable_context()
    pd, liquid = built.blocks["pd"], built.blocks["liquid"]
    buoyancy = liquid.GetOutputPort("buoyancy_force").Eval(liquid.GetMyContextFromRoot(root))
    return pd.weight_share(buoyancy), pd.twist_bound(buoyancy)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--diagram", default="paper")
    parser.add_argument("--heights", type=float, nargs="*", default=[0.1, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.75, 1.0])
    parser.add_argument("--runs", nargs="*", default=[], metavar="S:I", help="random runs: rng seed S, index I")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    heights, runs = [], []
    for h in args.heights:
        _, _, scenario, environment = command_run(args.diagram, None, h, 0, 1.0, [])
        w, bound = start_share(scenario, environment)
        heights.append({"water_height": h, "weight_share": round(w, 4), "twist_bound": bound if math.isfinite(bound) else None})
        print(f"water {h:g} m: w {w:.4f}, twist bound {bound:g} rad", flush=True)
    for spec in args.runs:
        seed, index = (int(x) for x in spec.split(":"))
        c = sample_condition(seed, index)
        _, _, scenario, environment = random_run(seed, index, 1.0, [])
        w, bound = start_share(scenario, environment)
        runs.append({"rng_seed": seed, "index": index, "height": c["height"], "density": c["density"], "weight_share": round(w, 4)})
        print(f"rng seed {seed} run {index}: {c['height']:g} m, {c['density']:g} kg/m3: w {w:.4f}, twist bound {bound:g} rad", flush=True)
    if args.out:
        line = f"python tools/weight_share.py --diagram {args.diagram} --heights {' '.join(f'{h:g}' for h in args.heights)}"
        line += f" --runs {' '.join(args.runs)}" if args.runs else ""
        write_atomic(args.out, json.dumps({"command": line, "heights": heights, "runs": runs}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
