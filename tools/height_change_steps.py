"""What the controller reads and does per gait step around a water-height change of one random-envelope run.

    python tools/height_change_steps.py --rng-seed 17 --index 32 [--from 25] [--duration 35]
        [--liquid YAML ...] [--set YAML ...] [--out FILE.json]

Runs run INDEX of ``hydrowalk envelope --random N --rng-seed S`` (its condition, seed and
overlays), samples the blocks every 10 ms and prints one row per gait step from ``--from`` on:

- ``v``, ``vc``: the step's mean character-frame COM speed, sagittal and coronal [m/s];
- ``H``: the liquid height under the pelvis at the step end [m]; ``Hb``: the height the combiner
  reads its weights at (``!ReferenceCombiner.blend_height``) [m]; ``cells``: the weights of the
  step, by variant (``v0.7_h0.75:0.28``);
- ``foot_ref``: the highest swing-foot reference height h(phi) of the step [m]; ``foot``: the
  swing foot's highest point [m];
- ``buoy``: the mean buoyancy [N]; ``w``: the mean weight share 1 - B / (M g) [-]; ``drag``: the
  mean sagittal drag [N];
- ``f_sag``, ``f_cor``: the tuner's mean virtual force [N]; ``k_off``, ``k_off_c``: its sagittal
  and coronal K_off at the step end [m/s]; ``curve``: the mean of its sagittal key points at the
  step end [m/s]; ``dS``: the placement offset Delta_s at the step end [m];
- ``rec``: 1 if a recovery step ran; ``knee0``: the stance knee at the strike [rad];
  ``min_load``: the stance foot's lowest load over phase 0.2-0.6 [N].

``--liquid YAML`` overlays the run's environment after its own overlays, e.g. ``'liquid: {schedule:
[]}'`` for the run without its event, or ``'liquid: {height: 0.51, schedule: []}'`` for the new
height from the start. Each ``--set`` overlay applies to the diagram, as ``hydrowalk run --set``.
"""

import argparse
import json
import logging

import numpy as np
from random_run import add_run_arguments, random_run, run_record, started_simulation

from hydrowalk.environment import load_environment
from hydrowalk.metrics import character_frame_velocity
from hydrowalk.outputs import write_atomic
from hydrowalk.scenario import resolve_resource

PERIOD = 0.01
"""Sample period [s]."""


def sample_run(scenario, environment, t_from: float, duration: float) -> tuple[list[dict], dict, dict]:
    """Samples from ``t_from`` to ``duration`` (or the run's end), the variant names and the run's end."""
    built, simulator = started_simulation(scenario, environment)
    root = simulator.get_mutable_context()
    plant, model, blocks = built.plant, built.model, built.blocks
    pc = plant.GetMyMutableContextFromRoot(root)
    combiner = blocks["combiner"]
    grid = combiner.grid
    names = [p.stem.replace("walk_", "") for row in grid.paths for p in row]
    pd = blocks["pd"]
    feet = [model.bodies[n] for n in ("l_foot", "r_foot")]
    knee_q = [model.position_slice(f"{s}_knee").start for s in "lr"]
    foot_ids = {model.bodies[n].index(): side for side, pair in enumerate((("l_foot", "l_toes"), ("r_foot", "r_toes"))) for n in pair if n in model.bodies}

    def ctx(slot: str):
        return blocks[slot].GetMyContextFromRoot(root)

    def out(slot: str, port: str) -> np.ndarray:
        return np.asarray(blocks[slot].GetOutputPort(port).Eval(ctx(slot)))

    def port_in(slot: str, port: str) -> np.ndarray | None:
        system = blocks[slot]
        p = system.GetInputPort(port)
        return np.asarray(p.Eval(ctx(slot))) if p.HasValue(ctx(slot)) else None

    samples: list[dict] = []
    t = 0.0
    if t_from > 0.0:
        simulator.AdvanceTo(t_from)
        t = t_from
    while t < duration - 1e-9 and built.telemetry.status.status == "ok":
        t = min(t + PERIOD, duration)
        simulator.AdvanceTo(t)
        if built.telemetry.status.status != "ok":
            break
        phase = out("gait_phase", "gait_phase")
        stance = round(float(phase[0]))
        height = port_in("combiner", "surface_height_at_root")
        liquid = port_in("combiner", "liquid_state")
        h = float(height[0]) if height is not None else 0.0
        buoyancy = out("liquid", "buoyancy_force")
        curves = out("velocity_controller", "learned_velocity_curves")
        k = (len(curves) - 4) // 2
        contacts = plant.get_contact_results_output_port().Eval(pc)
        load = np.zeros(2)
        for i in range(contacts.num_point_pair_contacts()):
            info = contacts.point_pair_contact_info(i)
            side, sign = foot_ids.get(info.bodyB_index(), -1), 1.0
            if side < 0:
                side, sign = foot_ids.get(info.bodyA_index(), -1), -1.0
            if side >= 0:
                load[side] += sign * info.contact_force()[2]
        com_v = plant.CalcCenterOfMassTranslationalVelocityInWorld(pc, [model.instance])
        pelvis = plant.EvalBodyPoseInWorld(pc, model.bodies["pelvis"])
        R = pelvis.rotation().matrix()
        heading = float(np.arctan2(R[1, 0], R[0, 0]))
        x = plant.GetPositions(pc)
        samples.append(
            {
                "t": t,
                "stance": stance,
                "phi": float(phase[1]),
                "step": int(phase[2]),
                "H": h,
                "Hb": combiner.blend_height(h, liquid),
                "weights": out("combiner", "reference_weights").copy(),
                "foot_ref": float(out("combiner", "swing_foot_reference")[0]),
                "foot": float(plant.EvalBodyPoseInWorld(pc, feet[1 - stance]).translation()[2]),
                "buoy": float(buoyancy.reshape(-1, 3)[:, 2].sum()),
                "w": pd.weight_share(buoyancy),
                "drag_xy": out("liquid", "drag_force").reshape(-1, 3)[:, :2].sum(axis=0),
                "force": out("velocity_controller", "virtual_force").copy(),
                "curve": float(np.mean(curves[:k])),
                "k_off": float(curves[2 * k]),
                "k_off_c": float(curves[2 * k + 1]),
                "dS": float(out("foot_placement", "foot_placement_state")[1]),
                "rec": float(out("velocity_controller", "recovery")[0]),
                "com_v": np.asarray(com_v).copy(),
                "heading": heading,
                "knee": float(x[knee_q[stance]]),
                "load": load[stance],
            }
        )
    status = built.telemetry.status
    return samples, {"names": names}, {"status": status.status, "fall_time": status.time, "reason": status.reason}


def per_step(samples: list[dict], names: list[str]) -> list[dict]:
    """One row per gait step (module docstring)."""
    rows = []
    for step in sorted({s["step"] for s in samples}):
        ss = [s for s in samples if s["step"] == step]
        if len(ss) < 5:
            continue
        heading = np.array([s["heading"] for s in ss])
        sag, cor = character_frame_velocity(np.array([s["com_v"] for s in ss]), heading)
        c, sn = np.cos(heading), np.sin(heading)
        drag = np.array([s["drag_xy"] for s in ss])
        weights = ss[-1]["weights"]
        mid = [s["load"] for s in ss if 0.2 <= s["phi"] <= 0.6]
        rows.append(
            {
                "step": step,
                "start": round(ss[0]["t"], 2),
                "v": round(float(sag.mean()), 3),
                "vc": round(float(cor.mean()), 3),
                "H": round(ss[-1]["H"], 3),
                "Hb": round(ss[-1]["Hb"], 3),
                "cells": " ".join(f"{names[i]}:{weights[i]:.2f}" for i in np.flatnonzero(weights > 0.005)),
                "foot_ref": round(max(s["foot_ref"] for s in ss), 3),
                "foot": round(max(s["foot"] for s in ss), 3),
                "buoy": round(float(np.mean([s["buoy"] for s in ss])), 1),
                "w": round(float(np.mean([s["w"] for s in ss])), 3),
                "drag": round(float(np.mean(c * drag[:, 0] + sn * drag[:, 1])), 1),
                "f_sag": round(float(np.mean([s["force"][0] for s in ss])), 1),
                "f_cor": round(float(np.mean([s["force"][1] for s in ss])), 1),
                "curve": round(ss[-1]["curve"], 4),
                "k_off": round(ss[-1]["k_off"], 4),
                "k_off_c": round(ss[-1]["k_off_c"], 4),
                "dS": round(ss[-1]["dS"], 4),
                "rec": int(max(s["rec"] for s in ss) > 0.5),
                "knee0": round(ss[0]["knee"], 3),
                "min_load": round(min(mid), 1) if mid else None,
            }
        )
    return rows


COLUMNS = ("step", "start", "v", "vc", "H", "Hb", "foot_ref", "foot", "buoy", "w", "drag", "f_sag", "f_cor", "curve", "k_off", "k_off_c", "dS", "rec", "knee0", "min_load", "cells")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_run_arguments(parser, duration=60.0)
    parser.add_argument("--from", dest="t_from", type=float, default=0.0, help="first sampled time [s] (default 0)")
    parser.add_argument("--liquid", action="append", default=[], metavar="YAML", help="overlay on the run's environment (repeatable)")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    _condition, cell, scenario, environment = random_run(args.rng_seed, args.index, args.duration, args.set)
    if args.liquid:
        environment = load_environment(resolve_resource(cell.environment, "environments"), [*cell.environment_overlays, *args.liquid])
    samples, info, end = sample_run(scenario, environment, args.t_from, args.duration)
    rows = per_step(samples, info["names"])
    print(" ".join(f"{c:>8}" for c in COLUMNS))
    for row in rows:
        print(" ".join(f"{'' if row[c] is None else row[c]:>8}" for c in COLUMNS))
    print(f"status {end['status']} at {end['fall_time']} s: {end['reason']}")
    if args.out:
        command = f"python tools/height_change_steps.py --rng-seed {args.rng_seed} --index {args.index} --from {args.t_from:g} --duration {args.duration:g}"
        command += "".join(f" --liquid '{o}'" for o in args.liquid)
        record = run_record(command, cell, args.set, end)
        record["overlays"] += args.liquid
        write_atomic(args.out, json.dumps({**record, "steps": rows}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
