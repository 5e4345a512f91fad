"""Benchmark of the LiquidForces block on the Bip (not a test: numbers depend on the machine).

    python -m hydrowalk.bench.liquid [--quick] [--out FILE.json]

Measures (1) microseconds per evaluation of the block alone (inputs fixed to a
standing-and-moving Bip, cache invalidated before every evaluation, median over
repeats) for water heights 0, 0.5 and 1.0 m and element sizes 4, 2 and 1 cm; and
(2) the real-time factor of the standing Bip (joint PD through
``applied_generalized_force``, point contact, ``lagged``, dt 5e-4) without the
block and with it at 1.0 m.
"""

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np
from pydrake.geometry import SceneGraph
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, DiscreteContactApproximation, MultibodyPlant
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import BasicVector, Context, DiagramBuilder, LeafSystem

from hydrowalk.liquid._jit import HAVE_NUMBA
from hydrowalk.liquid.liquid_forces import LiquidForces, LiquidForcesSystem
from hydrowalk.liquid.medium import Liquid
from hydrowalk.model.character import CharacterSpec, load_character
from hydrowalk.model.plant import CharacterModel, add_character, add_ground, exclude_self_collisions


class JointPd(LeafSystem):
    """tau = -kp q - kd v on every joint coordinate (zero pose target), vectorized, plus a stiff
    PD of the floating base toward ``root_pose`` (a hand holding the pelvis: joint PD alone
    cannot hold the Bip up at gains that are stable at dt 5e-4, see the design notes)."""

    def __init__(
        self, plant: MultibodyPlant, model: CharacterModel, time_step: float, root_pose: RigidTransform
    ) -> None:
        LeafSystem.__init__(self)
        nq, nv = plant.num_positions(), plant.num_velocities()
        self._root_q = model.root.floating_positions_start()
        self._root_v = model.root.floating_velocities_start_in_v()
        self._root_target = np.asarray(root_pose.translation(), float)
        q_index, v_index, kp, kd = [], [], [], []
        for spec in model.spec.joints:
            joint = model.joints[spec.name]
            child = model.spec.body(spec.child)
            lever = np.asarray(spec.position_in_child, float)
            axes = {"revolute": [spec.axis], "universal": spec.axes, "ball": spec.frame_axes}[spec.type]
            for k, axis in enumerate(axes):
                a = np.asarray(axis, float) / np.linalg.norm(axis)
                # The child's inertia about this axis through the joint (zero pose: body axes = world axes).
                inertia = float(a @ np.diag(child.inertia) @ a) + child.mass * float(lever @ lever - (lever @ a) ** 2)
                # Explicit PD stays stable for kd dt / I and kp dt^2 / I well below 1 (design notes).
                damping = min(30.0, 0.25 * inertia / time_step)
                q_index.append(joint.position_start() + k)
                v_index.append(joint.velocity_start() + k)
                kd.append(damping)
                kp.append(min(400.0, 12.0 * damping))
        self._q, self._v = np.array(q_index), np.array(v_index)
        self._kp, self._kd = np.array(kp), np.array(kd)
        self._nq = nq
        self._tau = np.zeros(nv)
        self._state = self.DeclareVectorInputPort("state", BasicVector(nq + nv))
        self.DeclareVectorOutputPort(
            "applied_generalized_force", nv, self._calc, prerequisites_of_calc={self._state.ticket()}
        )

    def _calc(self, context: Context, output: BasicVector) -> None:
        x = self._state.Eval(context)
        tau = self._tau
        tau[self._v] = -self._kp * x[self._q] - self._kd * x[self._nq + self._v]
        # Floating base: q = [qw, qx, qy, qz, p], v = [omega_W, v_W], generalized force = [torque, force] (world).
        quaternion = x[self._root_q : self._root_q + 4]
        rotation_error = 2.0 * np.sign(quaternion[0] or 1.0) * quaternion[1:]
        position = x[self._root_q + 4 : self._root_q + 7]
        velocity = x[self._nq + self._root_v : self._nq + self._root_v + 6]
        tau[self._root_v : self._root_v + 3] = -500.0 * rotation_error - 50.0 * velocity[:3]
        tau[self._root_v + 3 : self._root_v + 6] = -5000.0 * (position - self._root_target) - 500.0 * velocity[3:]
        output.SetFromVector(tau)


def standing_height(spec: CharacterSpec) -> float:
    """Root height that puts the lowest contact sphere on the floor in the zero pose."""
    positions = spec.zero_pose_body_positions()
    lowest = min(positions[b.name][2] + np.asarray(s.center)[2] - s.radius for b in spec.bodies for s in b.contact)
    return -lowest


def bip_diagram(
    liquid: Liquid | None, element_size: float = 0.02, time_step: float = 5e-4
) -> tuple[object, MultibodyPlant, CharacterModel, LiquidForcesSystem | None]:
    spec = load_character()
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step)
    assert isinstance(scene_graph, SceneGraph)
    plant.set_discrete_contact_approximation(DiscreteContactApproximation.kLagged)
    model = add_character(plant, spec, scene_graph)
    add_ground(plant, 0.8)
    plant.Finalize()
    exclude_self_collisions(scene_graph, model)
    pd = builder.AddSystem(JointPd(plant, model, time_step, RigidTransform([0.0, 0.0, standing_height(spec)])))
    builder.Connect(plant.get_state_output_port(), pd.GetInputPort("state"))
    builder.Connect(pd.GetOutputPort("applied_generalized_force"), plant.get_applied_generalized_force_input_port())
    system = None
    if liquid is not None:
        volumes = {model.bodies[b.name]: b.volume for b in spec.bodies}
        system = builder.AddSystem(LiquidForcesSystem(plant, volumes, liquid, LiquidForces(element_size=element_size)))
        builder.Connect(plant.get_body_poses_output_port(), system.GetInputPort("body_poses"))
        builder.Connect(plant.get_body_spatial_velocities_output_port(), system.GetInputPort("body_spatial_velocities"))
        builder.Connect(system.GetOutputPort("applied_spatial_force"), plant.get_applied_spatial_force_input_port())
    return builder.Build(), plant, model, system


def time_evaluation(height: float, element_size: float, repeats: int, per_repeat: int) -> tuple[float, float, int]:
    """Median and best microseconds per evaluation of the block alone, and its element count."""
    diagram, plant, model, system = bip_diagram(Liquid(height=height), element_size)
    assert system is not None
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    plant.SetFreeBodyPose(plant_context, model.root, RigidTransform([0.0, 0.0, standing_height(model.spec)]))
    rng = np.random.default_rng(0)
    velocities = 0.5 * rng.normal(size=plant.num_velocities())
    velocities[3] = 0.7  # walking pace forward
    plant.SetVelocities(plant_context, velocities)
    block_context = system.CreateDefaultContext()
    poses = system.GetInputPort("body_poses").FixValue(
        block_context, plant.get_body_poses_output_port().Eval(plant_context)
    )
    system.GetInputPort("body_spatial_velocities").FixValue(
        block_context, plant.get_body_spatial_velocities_output_port().Eval(plant_context)
    )
    port = system.GetOutputPort("applied_spatial_force")
    port.Eval(block_context)  # compile / warm up
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(per_repeat):
            poses.GetMutableData()  # marks the input changed: the next Eval recomputes
            port.Eval(block_context)
        samples.append((time.perf_counter() - start) / per_repeat * 1e6)
    return float(np.median(samples)), float(np.min(samples)), system.num_elements


def real_time_factor(liquid: Liquid | None, duration: float) -> dict:
    diagram, plant, model, _ = bip_diagram(liquid)
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    plant.SetFreeBodyPose(plant_context, model.root, RigidTransform([0.0, 0.0, standing_height(model.spec)]))
    simulator = Simulator(diagram, context)
    simulator.set_target_realtime_rate(0.0)
    simulator.Initialize()
    simulator.AdvanceTo(0.05)  # warm up (numba compile, caches)
    start = time.perf_counter()
    simulator.AdvanceTo(0.05 + duration)
    wall = time.perf_counter() - start
    root_height = plant.EvalBodyPoseInWorld(plant_context, model.root).translation()[2]
    return {
        "real_time_factor": duration / wall,
        "simulated_s": duration,
        "wall_s": wall,
        "root_height_end_m": float(root_height),
    }


def run_liquid_bench(quick: bool = False) -> dict:
    """Run the benchmark; ``quick`` shortens repeats and simulated time (for smoke tests)."""
    repeats, per_repeat, duration = (3, 50, 0.2) if quick else (15, 400, 2.0)
    evaluations = []
    for element_size in (0.04, 0.02, 0.01):
        for height in (0.0, 0.5, 1.0):
            median, best, elements = time_evaluation(height, element_size, repeats, per_repeat)
            evaluations.append(
                {
                    "water_height_m": height,
                    "element_size_m": element_size,
                    "elements": elements,
                    "us_per_evaluation": median,
                    "us_per_evaluation_best_repeat": best,
                }
            )
    return {
        "command": "python -m hydrowalk.bench.liquid" + (" --quick" if quick else ""),
        "machine": {
            "platform": platform.platform(),
            "processor": platform.processor() or platform.machine(),
            "cpus": os.cpu_count(),
        },
        "numba": HAVE_NUMBA,
        "evaluation": evaluations,
        "standing_bip_dt_5e-4": {
            "without_liquid": real_time_factor(None, duration),
            "with_liquid_1.0m_2cm": real_time_factor(Liquid(height=1.0), duration),
        },
    }


def _print_table(result: dict) -> None:
    print(f"LiquidForces on the Bip (numba: {result['numba']})")
    print(f"{'element size':>12} {'height':>7} {'elements':>8} {'us/eval':>8} {'best':>6}")
    for row in result["evaluation"]:
        size, height, count = row["element_size_m"] * 100, row["water_height_m"], row["elements"]
        median, best = row["us_per_evaluation"], row["us_per_evaluation_best_repeat"]
        print(f"{size:>10.0f}cm {height:>6.1f}m {count:>8d} {median:>8.1f} {best:>6.1f}")
    for name, value in result["standing_bip_dt_5e-4"].items():
        print(
            f"standing Bip, {name}: {value['real_time_factor']:.2f}x real time (root at {value['root_height_end_m']:.3f} m)"
        )


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, help="write the results as JSON to this file")
    parser.add_argument("--quick", action="store_true", help="few repeats and 0.2 s simulations (smoke test)")
    args = parser.parse_args(argv)
    result = run_liquid_bench(quick=args.quick)
    _print_table(result)
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
