"""Models that hydrowalk did not build, in a pool: an example file and its runner.

An example file (``hydrowalk/examples/*.yaml``, tag-free YAML read into ``PoolExample``)
names SDFormat or URDF files, where each model starts, the liquid, and the
``LiquidForces`` options. ``build_pool_example`` parses the models with Drake's
Parser into one plant (ground plane at z = 0 if asked), adds the liquid block on
every body of the models through ``add_liquid`` (volumes read from the SceneGraph),
and holds actuated joints at their start angles with a Drake ``PidController``.
``run_pool_example`` simulates it and reports, per model, where it ended and what
the liquid did. ``hydrowalk example NAME`` runs one from the command line.
"""

import dataclasses
import math
import time
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_load_typed
from pydrake.geometry import HalfSpace
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.math import SpatialVelocity
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlant, CoulombFriction, MultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import ModelInstanceIndex
from pydrake.systems.analysis import Simulator
from pydrake.systems.controllers import PidController
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from hydrowalk.errors import ConfigError
from hydrowalk.liquid.liquid_forces import LiquidBodyOptions, LiquidForces, LiquidForcesSystem, add_liquid
from hydrowalk.liquid.medium import Liquid

EXAMPLES_DIR = Path(__file__).parent


@dataclasses.dataclass
class ModelStart:
    """Where one model instance starts and what its joint controller holds."""

    position: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    """Start position of the model's floating base (its first body) in the world [m]."""
    rpy: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    """Start orientation of the floating base, roll-pitch-yaw [rad]."""
    velocity: list[float] = dataclasses.field(default_factory=lambda: [0.0] * 6)
    """Start spatial velocity of the floating base, [omega, v] in the world [rad/s, m/s]."""
    joint_positions: dict[str, float] = dataclasses.field(default_factory=dict)
    """Start angles of named joints (others 0), also the targets the joint controller holds [rad]."""
    kp: float = 200.0
    """Proportional gain of the joint controller on every actuated joint [N m/rad]."""
    kd: float = 5.0
    """Derivative gain of the joint controller [N m s/rad]."""


@dataclasses.dataclass
class PoolExample:
    name: str = ""
    """Example name."""
    description: str = ""
    """What the example shows."""
    models: list[str] = dataclasses.field(default_factory=list)
    """SDFormat (.sdf) or URDF (.urdf) files, relative to the example file; every model in them is added."""
    starts: dict[str, ModelStart] = dataclasses.field(default_factory=dict)
    """Start of each model instance, by instance name (others start at the origin, at rest)."""
    liquid: Liquid = dataclasses.field(default_factory=Liquid)
    """The liquid (surface height above the floor at z = 0, density, viscosity, current)."""
    liquid_forces: LiquidForces = dataclasses.field(default_factory=lambda: LiquidForces(geometry="proximity"))
    """Options of the liquid block; ``geometry`` is the SceneGraph role the volumes are read from."""
    ground: bool = True
    """Add a floor (half-space at z = 0)."""
    friction: float = 0.8
    """Coulomb friction of the floor (static = dynamic) [-]."""
    duration: float = 5.0
    """Simulated time [s]."""
    time_step: float = 1e-3
    """Plant time step [s]."""
    sample_period: float = 0.01
    """Period at which the report's time series are sampled [s]."""


@dataclasses.dataclass
class BuiltPoolExample:
    diagram: Diagram
    plant: MultibodyPlant
    liquid: LiquidForcesSystem
    instances: list[ModelInstanceIndex]
    example: PoolExample
    starts: list[tuple[ModelInstanceIndex, ModelStart]]


def resolve_example(name: str) -> Path:
    """An example file by path, or by name among the shipped ones."""
    path = Path(name)
    if path.suffix in (".yaml", ".yml") and path.exists():
        return path
    shipped = EXAMPLES_DIR / f"{name}.yaml"
    if shipped.exists():
        return shipped
    names = sorted(p.stem for p in EXAMPLES_DIR.glob("*.yaml"))
    raise ConfigError(f"example {name!r}: no such file or shipped example; shipped: {', '.join(names)}")


def load_pool_example(path: Path | str) -> tuple[PoolExample, Path]:
    path = resolve_example(str(path))
    try:
        example = yaml_load_typed(schema=PoolExample, filename=str(path))
    except RuntimeError as error:
        raise ConfigError(f"{path}: {str(error).splitlines()[0]}") from None
    if not example.models:
        raise ConfigError(f"{path}: models: empty; give at least one model file")
    for key in ("duration", "time_step", "sample_period"):
        value = getattr(example, key)
        if not (math.isfinite(value) and value > 0):
            raise ConfigError(f"{path}: {key}: {value!r} must be a number > 0")
    return example, path


def build_pool_example(example: PoolExample, source: Path) -> BuiltPoolExample:
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(time_step=example.time_step, contact_model="point"), builder)
    parser = Parser(plant)
    instances, starts = [], []
    for k, name in enumerate(example.models):
        file = (source.parent / name).resolve()
        if not file.exists():
            raise ConfigError(f"{source}: models[{k}]: {name!r} not found")
        instances += parser.AddModels(str(file))
    names = [plant.GetModelInstanceName(instance) for instance in instances]
    for name in example.starts:
        if name not in names:
            raise ConfigError(f"{source}: starts.{name}: no model instance of that name; instances: {', '.join(names)}")
    starts = [(instance, example.starts.get(name, ModelStart())) for instance, name in zip(instances, names, strict=True)]
    if example.ground:
        friction = CoulombFriction(example.friction, example.friction)
        plant.RegisterCollisionGeometry(plant.world_body(), RigidTransform(), HalfSpace(), "ground", friction)
    plant.Finalize()
    config = example.liquid_forces
    options = {name: option for name, option in config.body_options.items() if isinstance(option, LiquidBodyOptions)}
    try:
        liquid = add_liquid(
            builder,
            plant,
            scene_graph,
            example.liquid,
            config,
            model_instances=instances,
            bodies=config.bodies,
            role=config.geometry,
            body_options=options,
        )
    except ConfigError as error:
        raise ConfigError(f"{source}: liquid_forces: {error}") from None
    if plant.num_actuators() > 0:
        _hold_joints(builder, plant, starts)
    diagram = builder.Build()
    return BuiltPoolExample(diagram, plant, liquid, instances, example, starts)


def _hold_joints(builder: DiagramBuilder, plant: MultibodyPlant, starts) -> None:
    """A PidController (no integral term) holding every actuated joint at its start angle."""
    joints, kp, kd, targets = [], [], [], []
    targets_of = {int(instance): model for instance, model in starts}
    for index in plant.GetJointActuatorIndices():
        joint = plant.get_joint_actuator(index).joint()
        model = targets_of[int(joint.model_instance())]
        joints.append(joint.index())
        kp.append(model.kp)
        kd.append(model.kd)
        targets.append(model.joint_positions.get(joint.name(), 0.0))
    n = len(joints)
    selector = plant.MakeStateSelectorMatrix(joints)
    pid = builder.AddSystem(PidController(selector, np.array(kp), np.zeros(n), np.array(kd)))
    pid.set_name("joint_controller")
    desired = builder.AddSystem(ConstantVectorSource(np.concatenate([targets, np.zeros(n)])))
    builder.Connect(plant.get_state_output_port(), pid.get_input_port_estimated_state())
    builder.Connect(desired.get_output_port(), pid.get_input_port_desired_state())
    builder.Connect(pid.get_output_port_control(), plant.get_actuation_input_port())


def set_start(built: BuiltPoolExample, plant_context) -> None:
    plant = built.plant
    for instance, model in built.starts:
        bodies = [plant.get_body(i) for i in plant.GetBodyIndices(instance)]
        base = next((b for b in bodies if b.is_floating_base_body()), None)
        if base is not None:
            X = RigidTransform(RollPitchYaw(model.rpy), np.asarray(model.position, float))
            plant.SetFreeBodyPose(plant_context, base, X)
            plant.SetFreeBodySpatialVelocity(plant_context, base, SpatialVelocity(np.asarray(model.velocity, float)))
        for name, angle in model.joint_positions.items():
            if not plant.HasJointNamed(name, instance):
                raise ConfigError(f"joint_positions: {name!r} is not a joint of {plant.GetModelInstanceName(instance)}")
            joint = plant.GetJointByName(name, instance)
            if joint.num_positions() != 1:
                raise ConfigError(f"joint_positions: {name!r} has {joint.num_positions()} coordinates; allowed: 1-DOF joints")
            q = plant.GetPositions(plant_context)
            q[joint.position_start()] = angle
            plant.SetPositions(plant_context, q)


def _body_report(built: BuiltPoolExample, liquid_context) -> dict:
    system = built.liquid
    volume = system.GetOutputPort("immersed_volume").Eval(liquid_context)
    buoyancy = np.reshape(system.GetOutputPort("buoyancy_force").Eval(liquid_context), (-1, 3))
    centre = np.reshape(system.GetOutputPort("buoyancy_center").Eval(liquid_context), (-1, 3))
    drag = np.reshape(system.GetOutputPort("drag_force").Eval(liquid_context), (-1, 3))
    report = {}
    for b, name in enumerate(system.body_names):
        report[name] = {
            "immersed_volume": float(volume[b]),
            "buoyancy_force": buoyancy[b].tolist(),
            "buoyancy_center": centre[b].tolist(),
            "drag_force": drag[b].tolist(),
        }
    return report


def run_pool_example(built: BuiltPoolExample) -> dict:
    """Simulate and report: status, per model the base's final pose and velocity and its
    sampled height and roll, per body the liquid's final volume, buoyancy and drag."""
    example, plant = built.example, built.plant
    simulator = Simulator(built.diagram)
    context = simulator.get_mutable_context()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    liquid_context = built.liquid.GetMyContextFromRoot(context)
    set_start(built, plant_context)
    simulator.Initialize()
    bases = {}
    for instance in built.instances:
        floating = [plant.get_body(i) for i in plant.GetBodyIndices(instance) if plant.get_body(i).is_floating_base_body()]
        if floating:
            bases[plant.GetModelInstanceName(instance)] = floating[0]
    series = {name: {"time": [], "height": [], "roll": [], "pitch": [], "vertical_speed": []} for name in bases}
    status, reason = "ok", ""
    start = time.perf_counter()
    steps = max(1, round(example.duration / example.sample_period))

    def sample() -> None:
        for name, body in bases.items():
            X = plant.EvalBodyPoseInWorld(plant_context, body)
            V = plant.EvalBodySpatialVelocityInWorld(plant_context, body)
            rpy = RollPitchYaw(X.rotation()).vector()
            s = series[name]
            s["time"].append(float(context.get_time()))
            s["height"].append(float(X.translation()[2]))
            s["roll"].append(float(rpy[0]))
            s["pitch"].append(float(rpy[1]))
            s["vertical_speed"].append(float(V.translational()[2]))

    sample()
    try:
        for k in range(1, steps + 1):
            simulator.AdvanceTo(min(example.duration, k * example.sample_period))
            sample()
            if not np.all(np.isfinite(plant.GetPositions(plant_context))):
                status, reason = "diverged", "non-finite state"
                break
    except RuntimeError as error:
        status, reason = "diverged", str(error).splitlines()[0]
    wall = time.perf_counter() - start
    models = {}
    for name, body in bases.items():
        X = plant.EvalBodyPoseInWorld(plant_context, body)
        V = plant.EvalBodySpatialVelocityInWorld(plant_context, body)
        models[name] = {
            "position": X.translation().tolist(),
            "rpy": RollPitchYaw(X.rotation()).vector().tolist(),
            "velocity": V.get_coeffs().tolist(),
            "series": series[name],
        }
    bodies = _body_report(built, liquid_context) if status == "ok" else {}
    drag_power = float(built.liquid.GetOutputPort("drag_power").Eval(liquid_context)[0]) if status == "ok" else 0.0
    contact = plant.get_contact_results_output_port().Eval(plant_context)
    # Each pair's force acts on its body B; only its size matters for the floor's total.
    normal = abs(sum(float(contact.point_pair_contact_info(i).contact_force()[2]) for i in range(contact.num_point_pair_contacts())))
    return {
        "example": example.name,
        "status": status,
        "reason": reason,
        "sim_time": float(context.get_time()),
        "wall_time": wall,
        "total_mass": float(plant.CalcTotalMass(plant_context)),
        "models": models,
        "bodies": bodies,
        "total_buoyancy": float(sum(b["buoyancy_force"][2] for b in bodies.values())),
        "total_drag": np.sum([b["drag_force"] for b in bodies.values()], axis=0).tolist() if bodies else [0.0, 0.0, 0.0],
        "drag_power": drag_power,
        "ground_normal_force": normal,
    }
