"""What friction a random-envelope run's liquid asks of the soles, before any simulation.

    python tools/traction_demand.py bench/results/envelope_random_40_s13.json [--out FILE.json]
    python tools/traction_demand.py --draw 300 --rng-seed 0 [--out FILE.json]

In a steady walk through a liquid the mean friction under the feet balances the mean drag, and
friction can use only the weight less buoyancy, so ``demand`` = drag / (weight − buoyancy) is a
share of the sole's Coulomb limit μ = 0.8 that no controller can exceed on average. For each run
of a summary this tool puts the Bip in the diagram's start pose at the run's depth and liquid,
moves every body forwards at the run's target speed (and, for a speed event, at its new speed),
and reads the liquid block's drag and buoyancy. The whole body moving at the COM speed is an
estimate: in a walk the stance leg moves slower and the swing leg faster. It prints one row per
run with its pass or failure; ``--draw N`` instead draws the first N conditions of a stream
without running them and reports how the estimate is distributed over the domain.
"""

import argparse
import json
import logging
from pathlib import Path

import numpy as np
from random_run import random_run

from hydrowalk.builder import build_diagram
from hydrowalk.outputs import write_atomic
from hydrowalk.runner import simulator_at_start

GRAVITY = 9.81
MU = 0.8
"""The Bip's sole friction coefficient (its Coulomb limit)."""
THRESHOLDS = (0.12, 0.2, 0.3, 0.4)
"""Estimated demands whose share of the domain ``--draw`` reports."""


def drag_and_buoyancy(built, context, speed: float) -> tuple[float, float]:
    """Forward drag (positive opposes the motion) and upward buoyancy [N], every body at ``speed``."""
    plant = built.plant
    pc = plant.GetMyMutableContextFromRoot(context)
    v = np.zeros(plant.num_velocities(built.model.instance))
    v[3] = speed  # the floating base's forward velocity; zero joint rates: every body translates at it
    plant.SetVelocities(pc, built.model.instance, v)
    liquid = built.blocks["liquid"]
    lc = liquid.GetMyContextFromRoot(context)
    drag = liquid.GetOutputPort("drag_force").Eval(lc).reshape(-1, 3)
    buoyancy = liquid.GetOutputPort("buoyancy_force").Eval(lc).reshape(-1, 3)
    return float(-drag[:, 0].sum()), float(buoyancy[:, 2].sum())


def demand_of(rng_seed: int, index: int) -> dict:
    condition, _cell, scenario, environment = random_run(rng_seed, index, 1.0, [])
    built = build_diagram(scenario, environment)
    context = simulator_at_start(built, scenario, initialize=False).get_mutable_context()
    weight = built.plant.CalcTotalMass(built.plant.GetMyContextFromRoot(context), [built.model.instance]) * GRAVITY
    speeds = [condition["sagittal"]]
    event = condition.get("event") or {}
    if event.get("kind") == "speed":
        speeds.append(event["sagittal_speed"])
    row = {"index": index}
    worst = 0.0
    for speed in speeds:
        drag, buoyancy = drag_and_buoyancy(built, context, speed)
        worst = max(worst, drag / (weight - buoyancy))
        row.setdefault("drag", []).append(round(drag, 1))
    row["buoyancy"] = round(buoyancy, 1)
    row["demand"] = round(worst, 3)
    return row


def draw(rng_seed: int, n: int, out: Path | None) -> int:
    """The estimate over the first ``n`` conditions of the stream: its quantiles and shares above thresholds."""
    demand = np.array([demand_of(rng_seed, i)["demand"] for i in range(n)])
    shares = {f">= {t:g}": round(float(np.mean(demand >= t)), 3) for t in THRESHOLDS}
    quantiles = {f"{q:g}": round(float(np.quantile(demand, q)), 3) for q in (0.5, 0.75, 0.9, 0.95, 0.99)}
    print(f"{n} conditions of rng seed {rng_seed}: demand quantiles {quantiles}; share of conditions {shares}")
    if out:
        command = f"python tools/traction_demand.py --draw {n} --rng-seed {rng_seed}"
        write_atomic(out, json.dumps({"command": command, "mu": MU, "quantiles": quantiles, "shares": shares, "demand": demand.tolist()}, indent=1) + "\n")
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("summary", type=Path, nargs="?", help="an envelope_random_*.json")
    parser.add_argument("--draw", type=int, help="instead of a summary: the first N conditions of --rng-seed's stream")
    parser.add_argument("--rng-seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="JSON file to write")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    if args.draw:
        return draw(args.rng_seed, args.draw, args.out)
    if args.summary is None:
        parser.error("give a summary file or --draw N")
    doc = json.loads(args.summary.read_text())
    rows = []
    print(f"{'run':>4} {'depth':>6} {'speed':>6} {'rho mu':>7} {'drag':>14} {'buoy':>6} {'demand':>7}  end")
    for result in doc["results"]:
        labels = dict(result["cell"]["labels"])
        row = demand_of(doc["rng_seed"], labels["index"])
        m = result["metrics"]
        row.update(
            depth=labels["height"], speed=labels["sagittal"], drag_factor=round(labels["density"] / 1000 * labels["viscosity"], 2),
            passed=result["passed"], status=m["status"], fall_time=m.get("fall_time"),
        )
        rows.append(row)
        end = "pass" if row["passed"] else f"FAIL {row['status']} {row['fall_time'] or ''}"
        drag = "/".join(f"{d:g}" for d in row["drag"])
        print(f"{row['index']:>4} {row['depth']:>6.3f} {row['speed']:>6.3f} {row['drag_factor']:>7.2f} {drag:>14} {row['buoyancy']:>6.0f} {row['demand']:>7.3f}  {end}")
    if args.out:
        write_atomic(args.out, json.dumps({"command": f"python tools/traction_demand.py {args.summary}", "mu": MU, "runs": rows}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
