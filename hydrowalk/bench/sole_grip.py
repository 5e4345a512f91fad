"""How much yaw torque a sole holds before it spins, against the Coulomb limit.

A free body carrying a vertical load stands on the floor on a set of contact spheres (the
Bip's sole by default, read from bip.yaml) with the plant settings of the shipped diagrams
(point contact, lagged discrete solver, 5e-4 s, stiction tolerance 1e-4 m/s). A yaw torque
about the vertical through the load's line of action grows linearly; the held torque is
the torque at the first sample whose yaw rate exceeds ``SLIP_RATE``. With rigid point
contacts each sphere can carry at most mu N_i of friction at its distance r_i from the
rotation axis, so the Coulomb limit of a pure spin is mu sum_i N_i r_i; a single loaded
sphere holds nothing.
"""

import dataclasses

import numpy as np
from pydrake.geometry import Sphere
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import AddMultibodyPlant, CoulombFriction, ExternallyAppliedSpatialForce, MultibodyPlantConfig
from pydrake.multibody.tree import SpatialInertia, UnitInertia
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from hydrowalk.model.plant import add_ground

GRAVITY = 9.81
SLIP_RATE = 0.02
"""Yaw rate taken as the onset of spinning [rad/s] (0.02 rad/s moves a sphere 7 cm out at 1.5 mm/s, fifteen times the stiction tolerance)."""


@dataclasses.dataclass
class GripResult:
    load: float
    """Vertical load on the sole [N]."""
    held_torque: float
    """Yaw torque at the onset of spinning [N m]."""
    coulomb_limit: float
    """mu x sum of each sphere's load times its distance from the axis [N m]."""
    sphere_loads: list[float]
    """Vertical force on each sphere just before the spin [N]."""


def sole_spheres(side: str = "l_foot") -> list[tuple[np.ndarray, float]]:
    """(centre in the foot frame [m], radius [m]) of each contact sphere of a Bip foot."""
    from hydrowalk.model.character import load_character

    spec = load_character()
    return [(np.asarray(s.center, float), float(s.radius)) for s in spec.body(side).contact]


def measure_yaw_grip(
    spheres: list[tuple[np.ndarray, float]],
    load: float,
    friction: float = 0.8,
    gripping: list[bool] | None = None,
    torque_rate: float | None = None,
    time_step: float = 5e-4,
    sample: float = 1e-3,
) -> GripResult:
    """Ramp a yaw torque on a body loaded by ``load`` [N] that stands on ``spheres`` and return the
    torque it held. The body's mass centre is above the spheres' centroid, so the load is shared
    equally by a symmetric set; spheres with ``gripping`` false are frictionless (they carry load
    but hold nothing, as the unloaded half of a rolled sole). The body then turns about the
    load-weighted centroid of the gripping spheres, which is where the Coulomb limit takes its
    arms. The torque grows at ``torque_rate`` [N m/s] (default: the limit of the four-sphere
    sole per 2 s)."""
    gripping = gripping if gripping is not None else [True] * len(spheres)
    centres = np.array([c for c, _ in spheres])
    centroid = centres.mean(axis=0)
    radius = max(r for _, r in spheres)
    lowest = float(np.min(centres[:, 2])) - radius
    builder = DiagramBuilder()
    config = MultibodyPlantConfig(time_step=time_step, contact_model="point", discrete_contact_approximation="lagged", penetration_allowance=1e-3, stiction_tolerance=1e-4)
    plant, scene_graph = AddMultibodyPlant(config, builder)
    mass = load / GRAVITY
    body = plant.AddRigidBody("sole", SpatialInertia(mass, centroid, UnitInertia.SolidBox(0.16, 0.09, 0.07).ShiftFromCenterOfMass(-centroid)))
    for k, (centre, r) in enumerate(spheres):
        mu = friction if gripping[k] else 0.0
        plant.RegisterCollisionGeometry(body, RigidTransform(centre), Sphere(r), f"sphere_{k}", CoulombFriction(mu, mu))
    add_ground(plant, friction)
    plant.Finalize()
    builder.ExportInput(plant.get_applied_spatial_force_input_port(), "applied")
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    plant.SetFreeBodyPose(plant_context, body, RigidTransform([0.0, 0.0, -lowest]))
    equal_limit = friction * load * float(np.mean(np.linalg.norm((centres - centroid)[:, :2], axis=1)))
    rate = torque_rate or max(equal_limit, 1e-3) / 2.0

    def apply(torque: float) -> None:
        force = ExternallyAppliedSpatialForce()
        force.body_index = body.index()
        force.p_BoBq_B = centroid
        force.F_Bq_W = SpatialForce([0.0, 0.0, torque], [0.0, 0.0, 0.0])
        diagram.get_input_port(0).FixValue(context, [force])

    apply(0.0)
    simulator.AdvanceTo(0.3)  # settle on the floor
    loads = _sphere_loads(plant, plant_context, len(spheres), scene_graph)
    t0 = context.get_time()
    held = None
    while held is None and context.get_time() - t0 < 20.0:
        torque = rate * (context.get_time() - t0)
        apply(torque)
        loads_now = _sphere_loads(plant, plant_context, len(spheres), scene_graph)
        simulator.AdvanceTo(context.get_time() + sample)
        yaw_rate = plant.EvalBodySpatialVelocityInWorld(plant_context, body).rotational()[2]
        if abs(yaw_rate) > SLIP_RATE:
            held = torque
        else:
            loads = loads_now
    X = plant.EvalBodyPoseInWorld(plant_context, body)
    grip = np.array(gripping, float) * loads
    points = np.array([(X @ c)[:2] for c, _ in spheres])
    axis = grip @ points / max(grip.sum(), 1e-12)
    limit = friction * float(np.dot(grip, np.linalg.norm(points - axis, axis=1)))
    return GripResult(load, float(held if held is not None else np.nan), limit, [float(v) for v in loads])


def _sphere_loads(plant, plant_context, count: int, scene_graph) -> np.ndarray:
    """Vertical contact force on each sphere, by the order of registration."""
    contacts = plant.get_contact_results_output_port().Eval(plant_context)
    inspector = scene_graph.model_inspector()
    loads = np.zeros(count)
    for i in range(contacts.num_point_pair_contacts()):
        info = contacts.point_pair_contact_info(i)
        pair = info.point_pair()
        for gid, sign in ((pair.id_A, -1.0), (pair.id_B, 1.0)):
            name = inspector.GetName(gid)
            if "sphere_" in name:
                loads[int(name.rsplit("_", 1)[1])] += abs(sign * info.contact_force()[2])
    return loads


CASES = {
    "four sole spheres (flat sole)": [True, True, True, True],
    "heel pair only (sole rolled onto its heel)": [True, True, False, False],
    "one heel sphere (sole on its heel edge)": [True, False, False, False],
}
"""Which of the Bip sole's spheres (heel inner/outer, front inner/outer, as in bip.yaml) grip."""


def main() -> None:
    """Write bench/results/sole_yaw_grip.json: the held yaw torque of each case at 300 and 600 N."""
    import json
    import sys
    from pathlib import Path

    out = Path(sys.argv[1] if len(sys.argv) > 1 else "bench/results/sole_yaw_grip.json")
    spheres = sole_spheres()
    rows = []
    for name, gripping in CASES.items():
        for load in (300.0, 600.0):
            r = measure_yaw_grip(spheres, load, gripping=gripping)
            rows.append({"case": name, "load": load, "held_torque": r.held_torque, "coulomb_limit": r.coulomb_limit, "sphere_loads": r.sphere_loads})
            print(f"{name:45s} {load:5.0f} N: held {r.held_torque:6.2f} N m, Coulomb limit {r.coulomb_limit:6.2f} N m", file=sys.stderr)
    doc = {"command": "python -m hydrowalk.bench.sole_grip", "friction": 0.8, "slip_rate": SLIP_RATE, "spheres": [[*c.tolist(), r] for c, r in spheres], "rows": rows}
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(doc, indent=1) + "\n")


if __name__ == "__main__":
    main()
