"""The stance foot's forward friction as the stance leg's statics predict it, against the contact's, for one random-envelope run.

    python tools/friction_estimate.py --rng-seed 16 --index 15 [--duration 9] [--period 0.005]
        [--bins 8] [--set YAML ...] [--out FILE.json]

Runs run INDEX of ``hydrowalk envelope --random N --rng-seed S`` (the same condition, seed and
overlays as ``tools/traction_steps.py``) and every ``--period`` seconds reads the applied joint
torques and computes the forward friction (along the pelvis's heading) that
``!TorqueLimiter {friction_share}`` reads from the stance hip's torque, the stance foot's measured
load and centre of pressure (``stance_leg_friction``: the leg's weight and statics, no inertia, no
liquid), and the friction the contact applies. It prints, per gait step and per phase bin
(``--bins`` of phase 0-0.8), the means of both over the stance foot's load (``pred`` and
``meas``), and per step the correlation of the two over the samples where the stance foot carries
more than 50 N. The JSON also holds the means in newtons and the load.
"""

import argparse
import itertools
import json
import logging

import numpy as np
from random_run import add_run_arguments, random_run, run_record, started_simulation

from hydrowalk.control.skeleton import Skeleton
from hydrowalk.control.torque_limiter import TorqueLimiter, stance_grip, stance_leg_friction
from hydrowalk.outputs import write_atomic

LOADED = 50.0
"""Stance load above which a sample counts for the correlation [N]."""


def sample_run(built, simulator, duration: float, period: float) -> dict[str, np.ndarray]:
    """Per sample: time, stance, phase, step, stance load, predicted and measured forward friction."""
    plant, model = built.plant, built.model
    skeleton = Skeleton(plant, model)
    grip = stance_grip(model, skeleton, TorqueLimiter(friction_share=1.0))
    root = simulator.get_mutable_context()
    blocks = built.blocks
    feet = [[plant.GetBodyByName(f"{s}_{n}", model.instance).index() for n in ("foot", "toes")] for s in ("l", "r")]
    rows: list[list[float]] = []
    t = root.get_time()
    while t < duration:
        t = min(t + period, duration)
        simulator.AdvanceTo(t)
        if built.telemetry.status.status != "ok":
            break
        pc = plant.GetMyContextFromRoot(root)
        phase = blocks["gait_phase"].get_output_port().Eval(blocks["gait_phase"].GetMyContextFromRoot(root))
        sensors = blocks["sensors"].get_output_port().Eval(blocks["sensors"].GetMyContextFromRoot(root))
        tau = blocks["torque_limiter"].GetOutputPort("applied_generalized_force").Eval(blocks["torque_limiter"].GetMyContextFromRoot(root))
        stance = round(float(phase[0]))
        R, p = sensors[grip.rotations].reshape(-1, 3, 3), sensors[grip.positions].reshape(-1, 3)
        load, cop = sensors[grip.load], sensors[grip.cop]
        pred, h, lx, ly, _ = stance_leg_friction(np.asarray(tau, float), stance, R, p, load, cop, grip.geometry)
        contacts = plant.get_contact_results_output_port().Eval(pc)
        force = np.zeros(3)
        for i in range(contacts.num_point_pair_contacts()):
            info = contacts.point_pair_contact_info(i)
            if info.bodyB_index() in feet[stance]:
                force += info.contact_force()
            elif info.bodyA_index() in feet[stance]:
                force -= info.contact_force()
        d = (ly, -lx)  # l = z x d
        meas = force[0] * d[0] + force[1] * d[1]
        rows.append([t, stance, float(phase[1]), float(phase[2]), float(load[stance]), pred if h > 0 else np.nan, meas])
    a = np.array(rows)
    return {k: a[:, i] for i, k in enumerate(("time", "stance", "phase", "step", "load", "pred", "meas"))}


def per_step(s: dict[str, np.ndarray], bins: int) -> list[dict]:
    """One row per gait step: per phase bin the mean predicted and measured friction over the mean load."""
    edges = np.linspace(0.0, 0.8, bins + 1)
    rows = []
    for step in np.unique(s["step"]):
        i = np.flatnonzero(s["step"] == step)
        if len(i) < 5:
            continue
        loaded = i[s["load"][i] > LOADED]
        ok = loaded[np.isfinite(s["pred"][loaded])]
        varies = len(ok) > 3 and np.std(s["pred"][ok]) > 0 and np.std(s["meas"][ok]) > 0
        corr = float(np.corrcoef(s["pred"][ok], s["meas"][ok])[0, 1]) if varies else None
        row = {"step": int(step), "start": round(float(s["time"][i[0]]), 3), "corr": None if corr is None else round(corr, 3), "bins": []}
        for a, b in itertools.pairwise(edges):
            m = i[(s["phase"][i] >= a) & (s["phase"][i] < b)]
            n = float(s["load"][m].mean()) if m.size else 0.0
            if n <= 1.0:
                row["bins"].append(None)
                continue
            pred, meas = float(np.nanmean(s["pred"][m])), float(s["meas"][m].mean())
            row["bins"].append(
                {
                    "phase": round(float(a), 3),
                    "load": round(n, 1),
                    "pred": round(pred, 1),
                    "meas": round(meas, 1),
                    "pred_ratio": round(pred / n, 3),
                    "meas_ratio": round(meas / n, 3),
                }
            )
        rows.append(row)
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_run_arguments(parser, duration=9.0)
    parser.add_argument("--period", type=float, default=0.005, help="sample period [s] (default 0.005)")
    parser.add_argument("--bins", type=int, default=8, help="phase bins over 0-0.8 (default 8)")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    _condition, cell, scenario, environment = random_run(args.rng_seed, args.index, args.duration, args.set)
    built, simulator = started_simulation(scenario, environment)
    samples = sample_run(built, simulator, args.duration, args.period)
    rows = per_step(samples, args.bins)
    print(f"{'step':>4} {'start':>6} {'corr':>5} | predicted / measured friction ratio per phase bin")
    for r in rows:
        cells = " ".join("     -     " if b is None else f"{b['pred_ratio']:5.2f}/{b['meas_ratio']:5.2f}" for b in r["bins"])
        corr = "  -  " if r["corr"] is None else f"{r['corr']:5.2f}"
        print(f"{r['step']:4d} {r['start']:6.2f} {corr} | {cells}")
    status = built.telemetry.status
    print(f"status {status.status} at {status.time} s: {status.reason}")
    if args.out:
        command = f"python tools/friction_estimate.py --rng-seed {args.rng_seed} --index {args.index} --duration {args.duration:g} --period {args.period:g} --bins {args.bins}"
        metrics = {"status": status.status, "fall_time": status.time if status.status != "ok" else None, "reason": status.reason}
        write_atomic(args.out, json.dumps({**run_record(command, cell, args.set, metrics), "steps": rows}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
