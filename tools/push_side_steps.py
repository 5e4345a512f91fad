"""Coronal balance of one random-envelope ball run, from before the hit to the end, per step and per sample.

    python tools/push_side_steps.py --rng-seed 15 --index 42 [--from 13] [--duration 18] [--period 0.01]
        [--set YAML ...] [--out FILE.json] [--keep-samples FROM TO]
    python tools/push_side_steps.py --diagram paper --speed 0.2 --water-height 0.5 [--seed 0] ...

Runs run INDEX of ``hydrowalk envelope --random N --rng-seed S`` (its condition, seed, overlays and
ball, thrown as the runner does), or with ``--diagram`` the run of ``hydrowalk run DIAGRAM --speed V
--water-height H --seed S``, and every ``--period`` seconds from ``--from`` reads, in the
heading frame (y to the left):

- the COM's position relative to the stance ankle and its velocity, and the capture point's
  coronal offset from the COM, v_y sqrt(h / g) (h the COM's height above the stance foot);
- the swing ankle's and its target's coronal offsets from the COM (``!ImmersedIpm``'s
  ``swing_foot_target``), whether the IPM drives the target, and whether the step is a recovery step;
- the ball's velocity and the COM's (world), for the momentum the hit gives;
- the swing hip's PD torque on the thigh's long axis with and without the stance hip's yaw excess
  (``yaw_excess_to_swing_hip``), the stance hip's yaw make-up before the sole's grip bound, and the
  thigh's twist rate relative to the pelvis; the weight share w = 1 - B / (M g) that ``!PdTracking``
  reads, whether the shallow twist bound is in force at it, the liquid drag's moment on the swing
  leg about its hip on the thigh's axis and the compensator's torque there, and the swing hip's torque on the thigh's axis
  without any twist bound (so that a sample where the bound stops the hand-over shows);
- the ground's vertical load on each foot, the pelvis's roll, and the stance and swing hips' and
  the stance ankle's roll torques as applied [N m] (positive rolls the child to the left about the
  heading's x axis).

- both axes: the capture point's sagittal offset v_x sqrt(h / g), the tuner's virtual force, the
  DOFs the torque limiter clamped, the knee angles (stance, swing), the pelvis's height and pitch,
  the stance foot's horizontal speed, and the tuner's K_off and Delta_avg (sagittal, coronal);
  the swing hip's angles (roll, pitch, twist) and their targets from ``!SwingIk``.

It prints one row per step: at its strike the swing foot's coronal offset from the COM and the
capture point's, at its start the COM velocity, the step's extreme coronal velocity, the lowest
stance load and the largest |hip roll| torques; then a row per step in both axes
(``per_step_balance``: duration, recovery, the IPM's share, the swing ankle, its target and the
capture point at the strike, the tuner's force at its bounds, the clamped DOFs, the swing hip's
twist range and its twist at the strike, the share of samples with the yaw excess handed over). ``--out`` writes
both tables (``steps``, ``balance_steps``) and every sample, or with ``--keep-samples`` only those
from FROM to TO seconds (the tables still cover every step).
"""

import argparse
import json
import logging
import math

import numpy as np
from joint_axes import axis_torque, dof_names, leg_drag_twist, thigh_axis_torque, twist_parts
from random_run import add_run_arguments, command_run, random_run, run_record, started_simulation

from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import GRAVITY
from hydrowalk.outputs import write_atomic
from hydrowalk.pushes import launch
from hydrowalk.runner import _heading

SOURCES = {
    "pd": ("pd", "pd_torque"),
    "compensator": ("compensator", "compensation_torque"),
    "tuner": ("velocity_controller", "velocity_torque"),
}
"""The torque sources split per hip: (block slot, output port)."""
HANDED_OVER = 20.0
"""Change of the swing hip's torque on the thigh's axis above which a sample counts as one where the yaw excess is handed over [N m]."""


def sample_run(rng_seed: int, index: int, start: float, duration: float, period: float, overlays: list[str], command: dict | None = None):
    if command is None:
        condition, cell, scenario, environment = random_run(rng_seed, index, duration, overlays)
    else:
        condition, cell, scenario, environment = command_run(
            command["diagram"], command["speed"], command["water_height"], command["seed"], duration, overlays
        )
    built, simulator = started_simulation(scenario, environment)
    plant, model, blocks = built.plant, built.model, built.blocks
    root = simulator.get_mutable_context()
    pc = plant.GetMyMutableContextFromRoot(root)
    pending = sorted(built.balls, key=lambda b: b.push.time)
    pushes = []

    def out(slot: str, port: str) -> np.ndarray:
        system = blocks[slot]
        return np.asarray(system.GetOutputPort(port).Eval(system.GetMyContextFromRoot(root)))

    names = dof_names(plant, model)
    ankles = ("l_ankle", "r_ankle")
    feet = [model.bodies[n] for n in ("l_foot", "r_foot")]
    rows, ended = [], "ok"
    t = 0.0
    while t < duration - 1e-9:
        nxt = min(t + (period if t >= start - 1e-9 else max(start - t, period)), duration)
        if pending and pending[0].push.time <= nxt:
            nxt = max(pending[0].push.time, t)
        simulator.AdvanceTo(nxt)
        t = root.get_time()
        if built.telemetry.status.status != "ok":
            s = built.telemetry.status
            ended = f"{s.status} at {s.time} s: {s.reason}"
            break
        if pending and t >= pending[0].push.time - 1e-12:
            ball = pending.pop(0)
            heading = _heading(plant.EvalBodyPoseInWorld(pc, model.root))
            pushes.append(launch(plant, pc, ball, model.bodies[ball.push.target], heading))
        if t < start - 1e-9:
            continue
        twists = twist_parts(blocks["pd"], root)
        phase = out("gait_phase", "gait_phase")
        stance = round(float(phase[0]))
        heading = _heading(plant.EvalBodyPoseInWorld(pc, model.root))
        c, s = math.cos(heading), math.sin(heading)
        hx, hy = np.array([c, s, 0.0]), np.array([-s, c, 0.0])
        com = plant.CalcCenterOfMassPositionInWorld(pc, [model.instance])
        v = plant.CalcCenterOfMassTranslationalVelocityInWorld(pc, [model.instance])
        ankle = [plant.GetJointByName(a, model.instance).frame_on_child().CalcPoseInWorld(pc).translation() for a in ankles]
        foot_z = plant.EvalBodyPoseInWorld(pc, feet[stance]).translation()[2]
        h = max(com[2] - foot_z, 0.1)
        target = out("foot_placement", "swing_foot_target")
        fps = out("foot_placement", "foot_placement_state")
        recovery = float(out("velocity_controller", "recovery")[0])
        tau = out("torque_limiter", "applied_generalized_force")
        sources = {k: out(slot, port) for k, (slot, port) in SOURCES.items()}
        force = out("velocity_controller", "virtual_force")
        sensors = out("sensors", "sensors")
        load = sensors[SensorLayout((len(sensors) - 16) // 18).foot_force]
        R_pelvis = plant.EvalBodyPoseInWorld(pc, model.root).rotation().matrix()
        swing = 1 - stance
        side = "lr"
        saturation = out("torque_limiter", "saturation")
        curves = out("velocity_controller", "learned_velocity_curves")
        q = plant.GetPositions(pc)
        pelvis_z = plant.EvalBodyPoseInWorld(pc, model.root).translation()[2]
        stance_foot_v = plant.EvalBodySpatialVelocityInWorld(pc, feet[stance]).translational()
        rows.append(
            {
                "time": round(t, 4),
                "stance": stance,
                "phase": round(float(phase[1]), 3),
                "step": int(phase[2]),
                "recovery": int(recovery > 0.5),
                "ipm": int(fps[0] > 0.5),
                "com_x": round(float((com - ankle[stance]) @ hx), 4),
                "com_y": round(float((com - ankle[stance]) @ hy), 4),
                "com_z": round(float(com[2]), 4),
                "v_x": round(float(v @ hx), 4),
                "v_y": round(float(v @ hy), 4),
                "capture_y": round(float(v @ hy) * math.sqrt(h / GRAVITY), 4),
                "swing_y": round(float((ankle[swing] - com) @ hy), 4),
                "target_y": round(float((target[:3] - com) @ hy), 4),
                "swing_x": round(float((ankle[swing] - com) @ hx), 4),
                "target_x": round(float((target[:3] - com) @ hx), 4),
                "load": [round(float(x), 1) for x in load],
                "pelvis_roll": round(math.atan2(R_pelvis[2, 1], R_pelvis[2, 2]), 4),
                "stance_hip_roll": round(axis_torque(plant, pc, model, f"{side[stance]}_hip", tau, hx), 1),
                "swing_hip_roll": round(axis_torque(plant, pc, model, f"{side[swing]}_hip", tau, hx), 1),
                "stance_ankle_roll": round(axis_torque(plant, pc, model, f"{side[stance]}_ankle", tau, hx), 1),
                "force_y": round(float(force @ hy), 1),
                **{
                    f"{leg}_hip_roll_{k}": round(axis_torque(plant, pc, model, f"{side[i]}_hip", src, hx), 1)
                    for k, src in sources.items()
                    for leg, i in (("stance", stance), ("swing", swing))
                },
                "swing_hip_yaw_pd": round(axis_torque(plant, pc, model, f"{side[swing]}_hip", sources["pd"], np.array([0.0, 0.0, 1.0])), 1),
                "stance_hip_yaw_pd": round(
                    axis_torque(plant, pc, model, f"{side[stance]}_hip", sources["pd"], np.array([0.0, 0.0, 1.0])), 1
                ),
                "swing_hip_yaw": round(axis_torque(plant, pc, model, f"{side[swing]}_hip", tau, np.array([0.0, 0.0, 1.0])), 1),
                "yaw_rates": [
                    round(float(plant.EvalBodySpatialVelocityInWorld(pc, model.bodies[b]).rotational()[2]), 2)
                    for b in ("pelvis", f"{side[swing]}_upper_leg", f"{side[stance]}_foot")
                ],
                "heading": round(heading, 3),
                **twists,
                "force_x": round(float(force @ hx), 1),
                "capture_x": round(float(v @ hx) * math.sqrt(h / GRAVITY), 4),
                "saturated": [names[i] for i in np.flatnonzero(saturation > 0.5)],
                "knee": [round(float(q[model.position_slice(f"{side[i]}_knee")][0]), 3) for i in (stance, swing)],
                "pelvis_z": round(float(pelvis_z), 4),
                "pelvis_pitch": round(math.asin(max(-1.0, min(1.0, -float(R_pelvis[2, 0])))), 4),
                "stance_foot_speed": round(float(np.hypot(stance_foot_v[0], stance_foot_v[1])), 3),
                "k_off": [round(float(x), 4) for x in curves[-4:-2]],
                "delta_avg": [round(float(x), 4) for x in curves[-2:]],
                "ball_v": [round(float(x), 3) for x in plant.EvalBodySpatialVelocityInWorld(pc, built.balls[0].body).translational()]
                if built.balls
                else None,
                "com_v": [round(float(x), 4) for x in v],
                "swing_target_hip": [round(float(x), 3) for x in out("swing_ik", "swing_leg_targets")[:5]],
                "swing_hip_q": [round(float(x), 3) for x in plant.GetPositions(pc)[model.position_slice(f"{side[swing]}_hip")]],
                "swing_twist_drag": round(
                    leg_drag_twist(
                        plant,
                        pc,
                        model,
                        blocks["liquid"],
                        out("liquid", "drag_force").reshape(-1, 3),
                        out("liquid", "drag_torque_about_parent").reshape(-1, 3),
                        side[swing],
                    ),
                    1,
                ),
                "swing_twist_compensator": round(thigh_axis_torque(plant, pc, model, side[swing], sources["compensator"]), 1),
            }
        )
    return condition, cell, rows, ended, pushes


def per_step(rows: list[dict]) -> list[dict]:
    steps = []
    for step in sorted({r["step"] for r in rows}):
        rs = [r for r in rows if r["step"] == step]
        if len(rs) < 3:
            continue
        first, last = rs[0], rs[-1]
        steps.append(
            {
                "step": step,
                "start": first["time"],
                "stance": "lr"[first["stance"]],
                "rec": first["recovery"],
                "v_y0": first["v_y"],
                "com_y0": first["com_y"],
                "v_y_ext": max((r["v_y"] for r in rs), key=abs),
                "end_swing_y": last["swing_y"],
                "end_target_y": last["target_y"],
                "end_capture_y": last["capture_y"],
                "min_load": min(r["load"][r["stance"]] for r in rs if 0.25 < r["phase"] < 0.75)
                if any(0.25 < r["phase"] < 0.75 for r in rs)
                else None,
                "st_hip": max((r["stance_hip_roll"] for r in rs), key=abs),
                "sw_hip": max((r["swing_hip_roll"] for r in rs), key=abs),
                "st_ankle": max((r["stance_ankle_roll"] for r in rs), key=abs),
            }
        )
    return steps


def per_step_balance(rows: list[dict]) -> list[dict]:
    """Per step, both axes (heading frame): its duration, the COM velocity at its start, the COM
    relative to the stance ankle after the strike, the swing ankle, its target and the capture point
    relative to the COM just before the next strike, the share of samples with the IPM on and with
    the tuner's force at its bounds, the DOFs the limiter clamped (samples), the lowest mid-stance
    load and pelvis height, the stance foot's fastest slide while loaded, the tuner's K_off and
    Delta_avg at the step's end, the swing hip's twist coordinate (its range over the step and its
    value just before the strike) and the share of samples in which the stance hip's yaw excess
    handed to the swing hip changes that hip's torque on the thigh's axis by more than
    ``HANDED_OVER``; the share in which the twist bound changes it by as much (against no bound),
    the range of the weight share w, the share of samples under the shallow twist bound and the
    ranges of the drag's moment on the swing leg and of the compensator's swing hip torque about the thigh's axis."""
    steps = []
    numbers = sorted({r["step"] for r in rows})
    for n, step in enumerate(numbers):
        rs = [r for r in rows if r["step"] == step]
        if len(rs) < 3:
            continue
        first, last = rs[0], rs[-1]
        following = [r for r in rows if r["step"] == numbers[n + 1]] if n + 1 < len(numbers) else []
        end = following[0]["time"] if following else last["time"]
        saturated: dict[str, int] = {}
        for r in rs:
            for name in r["saturated"]:
                saturated[name] = saturated.get(name, 0) + 1
        middle = [r["load"][r["stance"]] for r in rs if 0.25 < r["phase"] < 0.75]
        loaded = [r["stance_foot_speed"] for r in rs if r["load"][r["stance"]] > 50.0]
        twists = [r["swing_hip_q"][2] for r in rs if "swing_hip_q" in r]
        handed = [abs(r["swing_twist_pd"] - r["swing_twist_own_pd"]) > HANDED_OVER for r in rs if "swing_twist_pd" in r]
        blocked = [abs(r["swing_twist_pd"] - r["swing_twist_unbounded_pd"]) > HANDED_OVER for r in rs if "swing_twist_unbounded_pd" in r]
        shares = [r["weight_share"] for r in rs if "weight_share" in r]
        shallow = [r["shallow_bound"] for r in rs if "shallow_bound" in r]
        drag = [r["swing_twist_drag"] for r in rs if "swing_twist_drag" in r]
        fed = [r["swing_twist_compensator"] for r in rs if "swing_twist_compensator" in r]
        steps.append(
            {
                "step": step,
                "start": first["time"],
                "duration": round(end - first["time"], 3),
                "stance": "lr"[first["stance"]],
                "recovery": first["recovery"],
                "ipm_share": round(sum(r["ipm"] for r in rs) / len(rs), 2),
                "v0": [first["v_x"], first["v_y"]],
                "com0": [first["com_x"], first["com_y"]],
                "strike_swing": [last["swing_x"], last["swing_y"]],
                "strike_target": [last["target_x"], last["target_y"]],
                "strike_capture": [last["capture_x"], last["capture_y"]],
                "force_at_bound": [
                    round(sum(abs(r["force_x"]) >= 59.9 for r in rs) / len(rs), 2),
                    round(sum(abs(r["force_y"]) >= 99.9 for r in rs) / len(rs), 2),
                ],
                "saturated": saturated,
                "min_load": round(min(middle), 1) if middle else None,
                "min_pelvis_z": min(r["pelvis_z"] for r in rs),
                "max_slide": max(loaded) if loaded else None,
                "k_off": last["k_off"],
                "delta_avg": last["delta_avg"],
                "twist_range": [min(twists), max(twists)] if twists else None,
                "strike_twist": last["swing_hip_q"][2] if "swing_hip_q" in last else None,
                "handover_share": round(sum(handed) / len(handed), 2) if handed else None,
                "blocked_share": round(sum(blocked) / len(blocked), 2) if blocked else None,
                "weight_share_range": [min(shares), max(shares)] if shares else None,
                "shallow_bound_share": round(sum(shallow) / len(shallow), 2) if shallow else None,
                "drag_twist_range": [min(drag), max(drag)] if drag else None,
                "compensator_twist_range": [min(fed), max(fed)] if fed else None,
            }
        )
    return steps


def kept_samples(rows: list[dict], start: float, end: float) -> list[dict]:
    """The samples from ``start`` to ``end`` [s]."""
    return [r for r in rows if start - 1e-9 <= r["time"] <= end + 1e-9]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_run_arguments(parser, duration=60.0, command=True)
    parser.add_argument("--from", dest="start", type=float, default=0.0, help="first sample [s] (default 0)")
    parser.add_argument("--period", type=float, default=0.01, help="sample period [s] (default 0.01)")
    parser.add_argument("--keep-samples", type=float, nargs=2, metavar=("FROM", "TO"), help="write only the samples in [FROM, TO] s")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.ERROR)
    if args.diagram is None and (args.rng_seed is None or args.index is None):
        parser.error("give --rng-seed and --index, or --diagram")
    command = (
        None
        if args.diagram is None
        else {"diagram": args.diagram, "speed": args.speed, "water_height": args.water_height, "seed": args.seed}
    )
    _condition, cell, rows, ended, pushes = sample_run(args.rng_seed, args.index, args.start, args.duration, args.period, args.set, command)
    steps = per_step(rows)
    columns = list(steps[0]) if steps else []
    print(" ".join(f"{c:>12}" for c in columns))
    for row in steps:
        print(" ".join(f"{'' if row[c] is None else row[c]:>12}" for c in columns))
    balance = per_step_balance(rows)
    for row in balance:
        print(" ".join(f"{k}={v}" for k, v in row.items()))
    print(f"{ended}; pushes {pushes}")
    if args.out:
        if command is None:
            which = f"--rng-seed {args.rng_seed} --index {args.index}"
        else:
            which = f"--diagram {args.diagram}" + "".join(
                f" --{k.replace('_', '-')} {v:g}" for k, v in command.items() if k != "diagram" and v is not None
            )
        line = f"python tools/push_side_steps.py {which} --from {args.start:g} --duration {args.duration:g} --period {args.period:g}"
        if args.keep_samples:
            line += f" --keep-samples {args.keep_samples[0]:g} {args.keep_samples[1]:g}"
            rows = kept_samples(rows, *args.keep_samples)
        record = run_record(line, cell, args.set, {"status": ended.split(" ")[0], "fall_time": None, "reason": ended})
        write_atomic(
            args.out, json.dumps({**record, "pushes": pushes, "steps": steps, "balance_steps": balance, "samples": rows}, indent=1) + "\n"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
