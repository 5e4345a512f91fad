"""What a crossing between Python and Drake costs, at a mid-walk state of the paper stack.

    .venv/bin/python tools/crossing_costs.py --json bench/results/crossing_costs.json

Builds ``paper.yaml`` in 1.0 m of water, walks it to ``--time`` (default 1 s) and times, as the
median over ``--repeats`` calls in µs, the operations that the per-step and per-tick paths
repeat and that no block can make cheaper without changing how it meets Drake: reading the
plant's pose and velocity lists and converting them, building the liquid's force objects, a
cached ``Eval`` of a vector input, a block's read of its discrete state, an output's
``SetFromVector`` against writing into the output's own vector, ``has_input`` of a connected
input and ``HasValue`` of an unconnected one, a Python output's evaluation after its input
changed (the call from C++ into Python), a contact's accessors, and numba's dispatch of a call by
the number of its array arguments (and the same call made to the compiled entry point, without
the dispatcher's type matching; and the same arrays passed as one tuple). The walk's own per-block costs are ``hydrowalk bench``'s table.
"""

import argparse
import json
import os
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from pydrake.math import RigidTransform  # noqa: E402
from pydrake.multibody.math import SpatialForce, SpatialVelocity  # noqa: E402
from pydrake.systems.framework import LeafSystem  # noqa: E402

from hydrowalk._jit import HAVE_NUMBA  # noqa: E402
from hydrowalk.bench.envelope import source_commit  # noqa: E402
from hydrowalk.builder import build_diagram  # noqa: E402
from hydrowalk.environment import Environment  # noqa: E402
from hydrowalk.liquid.medium import Liquid  # noqa: E402
from hydrowalk.runner import simulator_at_start  # noqa: E402
from hydrowalk.scenario import load_scenario  # noqa: E402


def median_us(call: Callable[[], object], repeats: int, before: Callable[[], object] | None = None) -> float:
    """Median wall time of ``call`` in µs over ``repeats`` calls, ``before`` run untimed before each."""
    samples = []
    for _ in range(repeats):
        if before is not None:
            before()
        t0 = time.perf_counter()
        call()
        samples.append(time.perf_counter() - t0)
    return 1e6 * statistics.median(samples)


class _PassThrough(LeafSystem):
    """One vector input copied to one output: the least a Python block's output can do."""

    def __init__(self) -> None:
        super().__init__()
        self.u = self.DeclareVectorInputPort("u", 3)
        self.DeclareVectorOutputPort("y", 3, self._calc, prerequisites_of_calc={self.u.ticket()})

    def _calc(self, context, output) -> None:
        output.SetFromVector(self.u.Eval(context))


def _dispatch_costs(repeats: int) -> dict[str, float]:
    """numba's call overhead for a kernel that reads one element, by its number of array arguments,
    and for one that takes the same arrays as one tuple (compiled here, not cached; none without numba)."""
    if not HAVE_NUMBA:
        return {}
    import numba

    costs = {}
    bundle = numba.njit(lambda arrays: arrays[0][0])
    for n in (1, 10, 20, 40):
        names = ", ".join(f"a{i}" for i in range(n))
        namespace: dict = {}
        exec(f"def kernel({names}):\n    return a0[0]\n", namespace)  # a kernel of n arguments, built for the measurement
        kernel = numba.njit(namespace["kernel"])
        arrays = [np.zeros(3) for _ in range(n)]
        kernel(*arrays)
        costs[f"numba_call_{n}_array_arguments"] = median_us(lambda k=kernel, a=arrays: k(*a), repeats)
        entry = kernel.overloads[kernel.signatures[0]].entry_point
        costs[f"numba_entry_point_{n}_array_arguments"] = median_us(lambda e=entry, a=arrays: e(*a), repeats)
        arrays_tuple = tuple(arrays)
        bundle(arrays_tuple)
        costs[f"numba_call_{n}_arrays_in_one_tuple"] = median_us(lambda a=arrays_tuple: bundle(a), repeats)
    return costs


def crossing_costs(walk_time: float, repeats: int) -> dict:
    scenario = load_scenario("paper", [f"duration: {walk_time + 0.5}"])
    environment = Environment(name="water_1.0", liquid=Liquid(height=1.0))
    built = build_diagram(scenario, environment)
    simulator = simulator_at_start(built, scenario)
    context = simulator.get_mutable_context()
    plant = built.plant
    pc = plant.GetMyMutableContextFromRoot(context)
    simulator.AdvanceTo(walk_time)
    x = plant.GetPositionsAndVelocities(pc).copy()

    def invalidate() -> None:
        plant.SetPositionsAndVelocities(pc, x)

    poses_port, velocities_port = plant.get_body_poses_output_port(), plant.get_body_spatial_velocities_output_port()
    poses, velocities = poses_port.Eval(pc), velocities_port.Eval(pc)
    liquid = built.blocks["liquid"]
    result = liquid.result(liquid.GetMyContextFromRoot(context))
    wet = int(np.count_nonzero(result.table[:, 21]))
    force = result.force_objects[0]
    spatial_force = SpatialForce(result.rows[0])
    pd = built.blocks["pd"]
    sensors_port, pd_context = pd.GetInputPort("sensors"), pd.GetMyContextFromRoot(context)
    contacts = built.blocks["sensors"].GetInputPort("contact_results").Eval(built.blocks["sensors"].GetMyContextFromRoot(context))
    info = contacts.point_pair_contact_info(0)
    tuner = built.blocks["velocity_controller"]
    tuner_context = tuner.GetMyContextFromRoot(context)
    phase = built.blocks["gait_phase"]
    start_weight, phase_context = phase.GetInputPort("start_weight"), phase.GetMyContextFromRoot(context)
    nv = plant.num_velocities()
    vector = pd.get_output_port().Allocate().get_mutable_value()
    values = np.zeros(nv)

    def write_in_place() -> None:
        vector.get_mutable_value().fill(0.0)
    pass_through = _PassThrough()
    pass_context = pass_through.CreateDefaultContext()
    fixed = pass_through.u.FixValue(pass_context, np.zeros(3))
    output = pass_through.get_output_port()

    def set_force() -> None:
        force.F_Bq_W = spatial_force

    costs = {
        "body_poses_list_eval": median_us(lambda: poses_port.Eval(pc), repeats),
        "body_spatial_velocities_list_eval": median_us(lambda: velocities_port.Eval(pc), repeats),
        "poses_list_to_array": median_us(lambda: np.array(list(map(RigidTransform.GetAsMatrix34, poses))), repeats),
        "velocities_list_to_array": median_us(lambda: np.array(list(map(SpatialVelocity.get_coeffs, velocities))), repeats),
        "plant_kinematics_after_a_state_change": median_us(
            lambda: (poses_port.Eval(pc), velocities_port.Eval(pc)), repeats, before=invalidate
        ),
        "spatial_force_from_6_vector": median_us(lambda: SpatialForce(result.rows[0]), repeats),
        "set_F_Bq_W": median_us(set_force, repeats),
        "liquid_build_forces": median_us(lambda: (result.changed(), result.forces), repeats),
        "vector_input_eval_cached": median_us(lambda: sensors_port.Eval(pd_context), repeats),
        "python_output_eval_after_input_change": median_us(lambda: output.Eval(pass_context), repeats, before=fixed.GetMutableData),
        "input_change_only": median_us(lambda: None, repeats, before=fixed.GetMutableData),
        "contact_info_accessors": median_us(lambda: (info.bodyB_index(), info.contact_force(), info.contact_point()), repeats),
        "contact_point_pair_info": median_us(lambda: contacts.point_pair_contact_info(0), repeats),
        "discrete_state_get_value": median_us(lambda: tuner_context.get_discrete_state(0).get_value(), repeats),
        "context_get_time": median_us(lambda: tuner_context.get_time(), repeats),
        "has_input_connected": median_us(lambda: pd.has_input(sensors_port, pd_context), repeats),
        "has_value_unconnected": median_us(lambda: start_weight.HasValue(phase_context), repeats),
        "np_zeros_nv": median_us(lambda: np.zeros(nv), repeats),
        "set_from_vector_nv": median_us(lambda: vector.SetFromVector(values), repeats),
        "get_mutable_value_and_fill_nv": median_us(write_in_place, repeats),
    }
    costs.update(_dispatch_costs(repeats))
    return {
        "commit": source_commit(),
        "load_average": list(os.getloadavg()),
        "walk": f"paper.yaml in 1.0 m of water, dt {plant.time_step():g}, at t = {walk_time} s",
        "bodies_in_lists": len(poses),
        "wet_bodies": wet,
        "repeats": repeats,
        "median_us": costs,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time", type=float, default=1.0, help="walk this long before measuring [s]")
    parser.add_argument("--repeats", type=int, default=5000)
    parser.add_argument("--json", type=Path, help="also write the result here")
    args = parser.parse_args()
    result = crossing_costs(args.time, args.repeats)
    print(f"{result['walk']}: {result['bodies_in_lists']} bodies in the plant's lists, {result['wet_bodies']} wet")
    for name, us in result["median_us"].items():
        print(f"{us:9.2f} µs  {name}")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
