"""Stance-leg torques split by source, ground load and COM height of one random-envelope run.

    python tools/torque_sources.py --rng-seed 8 --index 0 [--duration 7.2] [--period 0.005]
        [--samples T0 T1] [--set YAML ...] [--out FILE.json]

Runs run INDEX of ``hydrowalk envelope --random N --rng-seed S`` (the same condition, seed and
overlays as ``tools/traction_steps.py``) and every ``--period`` seconds reads the blocks' outputs:
for the stance and swing knee, hip pitch and ankle pitch the PD (``pd_torque``), the compensator
(``compensation_torque``), the velocity tuner's virtual force (``velocity_torque``) and what the
limiter applied (``applied_generalized_force``, latched every 1 ms), each joint's angle, and the
feet's vertical load, the COM height and its vertical and forward velocity, the tuner's force,
the liquid's total drag (x) and buoyancy (z).

It prints one row per gait step:

- ``v``: mean forward COM velocity [m/s]; ``knee0``: stance knee angle just after the strike [rad];
- ``knee_pd0``: the stance knee's PD torque just after the strike [N m] (negative extends);
- ``knee_rate``: the stance knee's fastest extension [rad/s];
- ``vz_max``: the COM's largest upward velocity in the step [m/s] and ``at``: its phase;
- ``min_load``: the stance foot's lowest load between phase 0.2 and 0.65 [N]; ``unloaded``: how
  long it carried less than 20 N in that window [s];
- ``com_min``, ``com_max``: the COM's lowest and highest height in the step [m];
- ``buoyancy``: the step's mean buoyancy [N].

``--samples T0 T1`` also writes every sample between T0 and T1 into ``--out``.
"""

import argparse
import json
import logging

import numpy as np
from random_run import add_run_arguments, random_run, started_simulation

from hydrowalk.outputs import write_atomic

UNLOADED = 20.0
"""Stance load below which a mid-stance sample counts as unloaded [N]."""
JOINTS = ("knee", "hip", "ankle")
"""Joints logged per leg; for the hip and ankle their first DOF, the sagittal pitch."""


def _round(x, n: int = 1):
    return [round(float(v), n) for v in x]


def sample_run(rng_seed: int, index: int, duration: float, period: float, overlays: list[str]) -> tuple[dict, list[dict], str]:
    """The run's condition, its samples (see the module docstring) and how it ended."""
    condition, _cell, scenario, environment = random_run(rng_seed, index, duration, overlays)
    built, simulator = started_simulation(scenario, environment)
    root = simulator.get_mutable_context()
    plant, model, blocks = built.plant, built.model, built.blocks
    pc = plant.GetMyMutableContextFromRoot(root)
    v_index = [{j: model.velocity_slice(f"{s}_{j}").start for j in JOINTS} for s in "lr"]
    q_index = [{j: model.position_slice(f"{s}_{j}").start for j in JOINTS} for s in "lr"]
    nq = plant.num_positions()
    feet = {model.bodies[n].index(): side for side, pair in enumerate((("l_foot", "l_toes"), ("r_foot", "r_toes"))) for n in pair if n in model.bodies}

    def out(slot: str, port: str) -> np.ndarray:
        system = blocks[slot]
        return np.asarray(system.GetOutputPort(port).Eval(system.GetMyContextFromRoot(root)))

    rows: list[dict] = []
    t, ended = 0.0, "ok"
    while t < duration - 1e-9:
        t = min(t + period, duration)
        simulator.AdvanceTo(t)
        status = built.telemetry.status
        if status.status != "ok":
            ended = f"{status.status} at {status.time} s: {status.reason}"
            break
        phase = out("gait_phase", "gait_phase")
        stance = round(float(phase[0]))
        sources = [out("pd", "pd_torque"), out("compensator", "compensation_torque"), out("velocity_controller", "velocity_torque")]
        sources.append(out("torque_limiter", "applied_generalized_force"))
        x = plant.GetPositionsAndVelocities(pc)
        com = plant.CalcCenterOfMassPositionInWorld(pc, [model.instance])
        com_v = plant.CalcCenterOfMassTranslationalVelocityInWorld(pc, [model.instance])
        contacts = plant.get_contact_results_output_port().Eval(pc)
        load = np.zeros(2)
        for i in range(contacts.num_point_pair_contacts()):
            info = contacts.point_pair_contact_info(i)
            side, sign = feet.get(info.bodyB_index(), -1), 1.0  # the force is on body B
            if side < 0:
                side, sign = feet.get(info.bodyA_index(), -1), -1.0
            if side >= 0:
                load[side] += sign * info.contact_force()[2]
        row = {
            "time": round(t, 4),
            "stance": stance,
            "phase": round(float(phase[1]), 3),
            "step": int(phase[2]),
            "load": _round(load),
            "com_z": round(float(com[2]), 4),
            "com_vz": round(float(com_v[2]), 3),
            "com_vx": round(float(com_v[0]), 3),
            "virtual_force": _round(out("velocity_controller", "virtual_force")),
            "drag_x": round(float(out("liquid", "drag_force").reshape(-1, 3)[:, 0].sum()), 1),
            "buoyancy": round(float(out("liquid", "buoyancy_force").reshape(-1, 3)[:, 2].sum()), 1),
        }
        for label, side in (("stance", stance), ("swing", 1 - stance)):
            for j in JOINTS:
                d = v_index[side][j]
                row[f"{label}_{j}"] = {
                    "pd_comp_virtual_applied": _round(s[d] for s in sources),
                    "q": round(float(x[q_index[side][j]]), 3),
                    "v": round(float(x[nq + d]), 2),
                }
        rows.append(row)
    return condition, rows, ended


def per_step(rows: list[dict], period: float) -> list[dict]:
    """One summary per gait step (see the module docstring)."""
    steps = []
    for step in sorted({r["step"] for r in rows}):
        rs = [r for r in rows if r["step"] == step]
        if len(rs) < 10:
            continue
        side = rs[0]["stance"]
        mid = [r for r in rs if 0.2 < r["phase"] < 0.65]
        top = max(rs, key=lambda r: r["com_vz"])
        strike = rs[1]["stance_knee"]
        steps.append(
            {
                "step": step,
                "start": rs[0]["time"],
                "stance": "left" if side == 0 else "right",
                "v": round(float(np.mean([r["com_vx"] for r in rs])), 3),
                "knee0": strike["q"],
                "knee_pd0": strike["pd_comp_virtual_applied"][0],
                "knee_rate": min(r["stance_knee"]["v"] for r in rs),
                "vz_max": top["com_vz"],
                "at": top["phase"],
                "min_load": min(r["load"][side] for r in mid) if mid else None,
                "unloaded": round(period * sum(r["load"][side] < UNLOADED for r in mid), 3),
                "com_min": min(r["com_z"] for r in rs),
                "com_max": max(r["com_z"] for r in rs),
                "buoyancy": round(float(np.mean([r["buoyancy"] for r in rs])), 1),
            }
        )
    return steps


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_run_arguments(parser, duration=10.0)
    parser.add_argument("--period", type=float, default=0.005, help="sample period [s] (default 0.005)")
    parser.add_argument("--samples", type=float, nargs=2, metavar=("T0", "T1"), help="also write the samples between T0 and T1 [s]")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    condition, rows, ended = sample_run(args.rng_seed, args.index, args.duration, args.period, args.set)
    steps = per_step(rows, args.period)
    columns = list(steps[0]) if steps else []
    print(" ".join(f"{c:>9}" for c in columns))
    for s in steps:
        print(" ".join(f"{'' if s[c] is None else s[c]:>9}" for c in columns))
    print(ended)
    if args.out:
        command = f"python tools/torque_sources.py --rng-seed {args.rng_seed} --index {args.index} --duration {args.duration:g} --period {args.period:g}"
        command += (f" --samples {args.samples[0]:g} {args.samples[1]:g}" if args.samples else "") + "".join(f" --set '{s}'" for s in args.set)
        window = [r for r in rows if args.samples and args.samples[0] <= r["time"] <= args.samples[1]]
        summary = {"command": command, "condition": condition, "overlays": args.set, "end": ended, "steps": steps, "samples": window}
        write_atomic(args.out, json.dumps(summary, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
