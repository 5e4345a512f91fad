"""Joint torques by source, the compensator split into its gravity, buoyancy and drag parts, ground and liquid forces of one random-envelope run.

    python tools/torque_parts.py --rng-seed 12 --index 3 [--duration 8] [--log-period 0.01]
        [--set YAML ...] [--out FILE.json] [--npz FILE.npz]

Runs run INDEX of ``hydrowalk envelope --random N --rng-seed S`` (its condition, seed, overlays
and ball) and every ``--log-period`` seconds evaluates, in the simulated state, the torque
limiter's three inputs and the compensator's parts:

- ``pd``: ``!PdTracking``'s torque; ``velocity``: the velocity tuner's virtual force through J^T;
- ``gravity``, ``buoyancy``, ``drag_ff``: the compensator's torque with the weights only, its
  buoyancy part (with buoyancy minus without) and its drag feed-forward part;
- ``applied``: the latched torque the plant gets (after the limits);

plus the COM height and vertical velocity, the pelvis height, each foot's vertical load, the
liquid's total buoyancy and drag, the stance knee's gain factor. It prints one row per gait step
(means over the step of the stance knee's and the stance hip's and ankle's sagittal (pitch, about
the character's y axis) torques by source, COM height and buoyancy) and with ``--out`` writes the rows and the per-sample series
of those joints; ``--npz`` also writes every generalized force per sample.
"""

import argparse
import json
import logging
from pathlib import Path

import numpy as np
from random_run import add_run_arguments, random_run, started_simulation

from hydrowalk.outputs import write_atomic
from hydrowalk.pushes import launch
from hydrowalk.runner import _heading

SOURCES = ("pd", "gravity", "buoyancy", "drag_ff", "velocity", "applied")


def _port(system, name: str):
    for i in range(system.num_input_ports()):
        if system.get_input_port(i).get_name() == name:
            return system.get_input_port(i)
    return None


def sample(built, context) -> dict:
    """One sample of the quantities in the module docstring."""
    blocks, plant = built.blocks, built.plant
    pc = plant.GetMyContextFromRoot(context)
    limiter = blocks["torque_limiter"]
    lc = limiter.GetMyContextFromRoot(context)
    row: dict = {"time": context.get_time()}
    row["pd"] = limiter.GetInputPort("pd_torque").Eval(lc).copy()
    velocity = _port(limiter, "velocity_torque")
    row["velocity"] = velocity.Eval(lc).copy() if velocity is not None and velocity.HasValue(lc) else np.zeros_like(row["pd"])
    row["applied"] = limiter.get_output_port(0).Eval(lc).copy()
    comp = blocks["compensator"]
    cc = comp.GetMyContextFromRoot(context)
    sv = comp._sl.unpack(comp.GetInputPort("sensors").Eval(cc))
    stance = round(float(comp.GetInputPort("gait_phase").Eval(cc)[0]))
    sk = comp.skeleton
    total = comp.get_output_port(0).Eval(cc).copy()
    buoyancy = comp.GetInputPort("buoyancy_force").Eval(cc).reshape(-1, 3)
    center = comp.GetInputPort("buoyancy_center").Eval(cc).reshape(-1, 3)
    rows = comp._rows

    def generalized(tau_world: np.ndarray) -> np.ndarray:
        out = np.zeros(sk.nv)
        out[6:] = sk.torque_to_generalized(sv.R, tau_world)
        return out

    gravity = generalized(comp.joint_torques(sv.R, sv.p, stance))
    with_buoyancy = generalized(comp.joint_torques(sv.R, sv.p, stance, buoyancy[rows], center[rows]))
    row["gravity"] = gravity
    row["buoyancy"] = with_buoyancy - gravity
    row["drag_ff"] = total - with_buoyancy
    phase = blocks["gait_phase"].get_output_port(0).Eval(blocks["gait_phase"].GetMyContextFromRoot(context))
    row["phase"] = np.asarray(phase[:3]).copy()
    row["com"] = plant.CalcCenterOfMassPositionInWorld(pc, [built.model.instance]).copy()
    row["com_velocity"] = plant.CalcCenterOfMassTranslationalVelocityInWorld(pc, [built.model.instance]).copy()
    row["pelvis_z"] = plant.EvalBodyPoseInWorld(pc, built.model.root).translation()[2]
    liquid = blocks["liquid"]
    lq = liquid.GetMyContextFromRoot(context)
    row["buoyancy_body"] = liquid.GetOutputPort("buoyancy_force").Eval(lq).reshape(-1, 3)[:, 2].copy()
    row["drag_body"] = liquid.GetOutputPort("drag_force").Eval(lq).reshape(-1, 3).copy()
    pd = blocks["pd"]
    pdc = pd.GetMyContextFromRoot(context)
    b = pd.GetInputPort("buoyancy_force")
    row["knee_gain"] = pd.stance_knee_gain(b.Eval(pdc) if b.HasValue(pdc) else None)
    row["foot_force"] = np.asarray(sv.foot_force).copy()
    row["q"] = plant.GetPositions(pc, built.model.instance).copy()
    return row


def run(rng_seed: int, index: int, duration: float, period: float, sets: list[str]) -> tuple[list[dict], dict, object]:
    _condition, cell, scenario, environment = random_run(rng_seed, index, duration, sets)
    built, simulator = started_simulation(scenario, environment)
    context = simulator.get_mutable_context()
    plant_context = built.plant.GetMyMutableContextFromRoot(context)
    pending = sorted(built.balls, key=lambda ball: ball.push.time)
    samples = [sample(built, context)]
    n = round(duration / period)
    for k in range(1, n + 1):
        target = k * period
        if pending and pending[0].push.time <= target:
            simulator.AdvanceTo(max(pending[0].push.time, context.get_time()))
            ball = pending.pop(0)
            heading = _heading(built.plant.EvalBodyPoseInWorld(plant_context, built.model.root))
            launch(built.plant, plant_context, ball, built.model.bodies[ball.push.target], heading)
        status = simulator.AdvanceTo(target)
        samples.append(sample(built, context))
        if status.reason() == status.ReturnReason.kReachedTerminationCondition:
            break
    return samples, {key: value for key, value in cell.labels}, built


def per_step(samples: list[dict], dofs: dict[str, tuple[int, int]]) -> list[dict]:
    """Step means of the stance joints' torques by source (see the module docstring)."""
    phase = np.array([s["phase"] for s in samples])
    steps = phase[:, 2].astype(int)
    out = []
    for step in np.unique(steps):
        i = np.flatnonzero(steps == step)
        stance = int(phase[i[0], 0])
        side = "lr"[stance]
        row = {
            "step": int(step),
            "start": round(float(samples[i[0]]["time"]), 3),
            "stance": side,
            "com_z": round(float(np.mean([samples[k]["com"][2] for k in i])), 3),
            "com_z_end": round(float(samples[i[-1]]["com"][2]), 3),
            "pelvis_min": round(float(min(samples[k]["pelvis_z"] for k in i)), 3),
            "buoyancy": round(float(np.mean([samples[k]["buoyancy_body"].sum() for k in i])), 1),
            "load": round(float(np.mean([samples[k]["foot_force"].sum() for k in i])), 1),
            "knee_gain": round(float(np.mean([samples[k]["knee_gain"] for k in i])), 3),
        }
        for joint in ("knee", "hip_pitch", "ankle_pitch"):
            d = dofs[f"{side}_{joint}"]
            for source in SOURCES:
                row[f"{joint}_{source}"] = round(float(np.mean([samples[k][source][d] for k in i])), 1)
        out.append(row)
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_run_arguments(parser, duration=10.0)
    parser.add_argument("--log-period", type=float, default=0.01, help="sample period [s] (default 0.01)")
    parser.add_argument("--npz", type=Path)
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    samples, condition, built = run(args.rng_seed, args.index, args.duration, args.log_period, args.set)
    model = built.model
    dofs = {}
    for side in "lr":
        dofs[f"{side}_knee"] = model.velocity_slice(f"{side}_knee").start
        hip = model.velocity_slice(f"{side}_hip")
        ankle = model.velocity_slice(f"{side}_ankle")
        dofs[f"{side}_hip_pitch"] = hip.start  # the hip frame's first axis is the sagittal one (bip.yaml)
        dofs[f"{side}_ankle_pitch"] = ankle.start
    rows = per_step(samples, dofs)
    columns = list(rows[0])
    print(" ".join(f"{c[:11]:>11}" for c in columns))
    for row in rows:
        print(" ".join(f"{row[c]:>11}" for c in columns))
    status = built.telemetry.status
    print(f"status {status.status} at {status.time} s: {status.reason}")
    if args.out:
        command = f"python tools/torque_parts.py --rng-seed {args.rng_seed} --index {args.index} --duration {args.duration:g}"
        command += f" --log-period {args.log_period:g}" + "".join(f" --set '{s}'" for s in args.set)
        series = {
            "time": [round(float(s["time"]), 4) for s in samples],
            "phase": [[round(float(x), 3) for x in s["phase"]] for s in samples],
            "com_z": [round(float(s["com"][2]), 4) for s in samples],
            "com_vz": [round(float(s["com_velocity"][2]), 4) for s in samples],
            "pelvis_z": [round(float(s["pelvis_z"]), 4) for s in samples],
            "foot_load": [[round(float(x), 1) for x in s["foot_force"]] for s in samples],
            "buoyancy": [round(float(s["buoyancy_body"].sum()), 1) for s in samples],
            "drag": [[round(float(x), 1) for x in s["drag_body"].sum(axis=0)] for s in samples],
            "knee_gain": [round(float(s["knee_gain"]), 4) for s in samples],
        }
        for name, d in dofs.items():
            series[name] = {source: [round(float(s[source][d]), 1) for s in samples] for source in SOURCES}
        summary = {
            "command": command,
            "condition": condition,
            "status": status.status,
            "end": status.time,
            "reason": status.reason,
            "steps": rows,
            "series": series,
        }
        write_atomic(args.out, json.dumps(summary) + "\n")
    if args.npz:
        np.savez_compressed(args.npz, **{key: np.array([s[key] for s in samples]) for key in samples[0]})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
