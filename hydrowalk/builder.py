"""Build a Drake Diagram from a Scenario: plant, ground, pool, blocks, wiring, views.

Wiring is by port name. The namespace of outputs holds the plant's ``state``,
``body_poses``, ``body_spatial_velocities`` and ``contact_results``, the same poses and
velocities as one vector ``body_kinematics`` (``hydrowalk.body_kinematics``), the targets'
``target``, and every block output. Each block input is connected to the one
output of the same name; a block lists inputs it can do without in its
``optional_inputs`` attribute. Every block output whose name ends in ``_generalized_force``
(the controller's ``applied_generalized_force``, the liquid's ``liquid_generalized_force``, ...)
drives the plant's generalized-force input, summed by a Drake ``Adder`` when there are several;
a block output ``applied_spatial_force`` drives the spatial-force input unless the same block
also supplies a generalized force (the same forces, handed over once). The
``applied_generalized_force`` signal (logs, energy) remains the controller's torque alone.
"""

import dataclasses
from pathlib import Path

import numpy as np
from pydrake.geometry import Box as DrakeBox
from pydrake.geometry import Meshcat, MeshcatVisualizer, MeshcatVisualizerParams, Rgba, Role, SceneGraph
from pydrake.math import RigidTransform
from pydrake.multibody.meshcat import ContactVisualizer, ContactVisualizerParams
from pydrake.multibody.plant import AddMultibodyPlant, CoulombFriction, MultibodyPlant
from pydrake.systems.framework import Diagram, DiagramBuilder, InputPort, OutputPort, PortDataType, System
from pydrake.systems.primitives import Adder
from pydrake.visualization import VisualizationConfig

from hydrowalk.body_kinematics import BodyKinematicsSystem
from hydrowalk.build_context import BuildContext
from hydrowalk.control.skeleton import Skeleton
from hydrowalk.environment import Environment, floor_extent
from hydrowalk.errors import ConfigError
from hydrowalk.model.character import CharacterSpec
from hydrowalk.model.plant import CharacterModel, add_character, add_ground, exclude_self_collisions
from hydrowalk.model.sdformat import BIP_SDF_PATH, add_sdf_character
from hydrowalk.model.tree import PlantTree
from hydrowalk.pushes import Ball, add_balls
from hydrowalk.registry import REGISTRY
from hydrowalk.scenario import Scenario
from hydrowalk.targets import TargetSource, commanded_target
from hydrowalk.telemetry import Telemetry

PLANT_OUTPUTS = ("state", "body_poses", "body_spatial_velocities", "contact_results")
GENERALIZED_FORCE_SUFFIX = "_generalized_force"
"""Block outputs whose names end so are summed into the plant's generalized force (module docstring)."""


@dataclasses.dataclass
class BuiltDiagram:
    diagram: Diagram
    plant: MultibodyPlant
    model: CharacterModel
    telemetry: Telemetry
    blocks: dict[str, System]
    balls: list[Ball]
    meshcat: Meshcat | None
    scenario: Scenario
    environment: Environment


def add_scene(plant: MultibodyPlant, environment: Environment) -> None:
    """Floor (collision half-space plus a drawn slab) and, if enabled, pool walls."""
    ground = environment.ground
    add_ground(plant, ground.friction)
    (x0, x1), (y0, y1) = floor_extent(ground)
    plant.RegisterVisualGeometry(
        plant.world_body(), RigidTransform([(x0 + x1) / 2, (y0 + y1) / 2, -0.025]), DrakeBox(x1 - x0, y1 - y0, 0.05), "floor", np.asarray(ground.color, float)
    )
    pool = environment.pool
    if not pool.enabled:
        return
    x0, x1 = pool.x_range
    t, h, w = pool.wall_thickness, pool.wall_height, pool.width
    friction = CoulombFriction(ground.friction, ground.friction)
    walls = {
        "pool_wall_left": (RigidTransform([(x0 + x1) / 2, w / 2 + t / 2, h / 2]), DrakeBox(x1 - x0 + 2 * t, t, h)),
        "pool_wall_right": (RigidTransform([(x0 + x1) / 2, -w / 2 - t / 2, h / 2]), DrakeBox(x1 - x0 + 2 * t, t, h)),
        "pool_wall_back": (RigidTransform([x0 - t / 2, 0.0, h / 2]), DrakeBox(t, w, h)),
        "pool_wall_front": (RigidTransform([x1 + t / 2, 0.0, h / 2]), DrakeBox(t, w, h)),
    }
    # hydrowalk.viz.water draws the walls (with the water); here they only collide.
    for name, (X, box) in walls.items():
        plant.RegisterCollisionGeometry(plant.world_body(), X, box, name, friction)


def _outputs(system: System) -> dict[str, OutputPort]:
    return {system.get_output_port(i).get_name(): system.get_output_port(i) for i in range(system.num_output_ports())}


def _inputs(system: System) -> dict[str, InputPort]:
    return {system.get_input_port(i).get_name(): system.get_input_port(i) for i in range(system.num_input_ports())}


def build_diagram(
    scenario: Scenario,
    environment: Environment,
    meshcat: Meshcat | None = None,
    character: CharacterSpec | Path | str | None = None,
    recorder: Meshcat | None = None,
    view_period: float | None = None,
) -> BuiltDiagram:
    """The diagram of ``scenario`` in ``environment``.

    ``character`` is the character to build: by default the Bip's SDFormat file parsed by
    Drake (``hydrowalk/model/bip.sdf``); an SDFormat path made by
    ``hydrowalk.model.sdformat.character_sdf``; or a ``CharacterSpec`` built by hand
    (``hydrowalk.model.plant.add_character``). ``meshcat`` shows the diagram (with the water and
    a camera following the character) as the scenario's ``visualization`` says, drawn every
    ``view_period`` of simulated time [s] (default: its ``publish_period``); ``recorder``, a
    second Meshcat that no browser needs to watch, gets the same drawing every
    ``publish_period`` for recordings (``hydrowalk live`` saves replays from it, and draws its
    page on the wall clock with forced publishes and a long ``view_period``).
    """
    source = getattr(scenario, "source", "scenario")
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(scenario.plant, builder)
    plant.set_name("plant")
    scene_graph.set_name("scene_graph")
    if isinstance(character, CharacterSpec):
        model = add_character(plant, character, scene_graph)
    else:
        model = add_sdf_character(plant, character or BIP_SDF_PATH, scene_graph)
    add_scene(plant, environment)
    bodies = model.body_names()
    for i, push in enumerate(environment.pushes):
        if push.target not in bodies:
            raise ConfigError(f"{environment.name or 'environment'}: pushes[{i}].target: {push.target!r} is not a body; bodies: {', '.join(bodies)}")
    balls = add_balls(plant, environment.pushes, environment.ground.friction)
    plant.Finalize()
    exclude_self_collisions(scene_graph, model)
    if model.joints[model.spec.joints[0].name].position_start() != 7:
        raise RuntimeError("the character must be the first model instance with DOFs")

    providers: dict[str, tuple[str, OutputPort]] = {
        "state": ("plant", plant.get_state_output_port()),
        "body_poses": ("plant", plant.get_body_poses_output_port()),
        "body_spatial_velocities": ("plant", plant.get_body_spatial_velocities_output_port()),
        "contact_results": ("plant", plant.get_contact_results_output_port()),
    }
    tree = PlantTree(plant)  # one for all blocks, like the skeleton below
    kinematics = builder.AddSystem(BodyKinematicsSystem(plant, tree))
    kinematics.set_name("body_kinematics")
    builder.Connect(plant.get_state_output_port(), kinematics.GetInputPort("state"))
    providers["body_kinematics"] = ("body_kinematics", kinematics.get_output_port())
    targets = builder.AddSystem(TargetSource(commanded_target(scenario)))
    providers["target"] = ("targets", targets.get_output_port())

    skeleton = Skeleton(plant, model)  # one for all blocks: its index arrays are read-only
    blocks: dict[str, System] = {}
    for slot, config in scenario.blocks.items():
        block_type = REGISTRY.for_config(config)
        ctx = BuildContext(builder, plant, scene_graph, model, environment, scenario, meshcat, slot, source, skeleton, tree)
        system = block_type.factory(config, ctx)
        system.set_name(slot)
        builder.AddSystem(system)
        blocks[slot] = system
        for name, port in _outputs(system).items():
            if name in providers and providers[name][0] != "targets":  # a block's target replaces the schedule
                raise ConfigError(
                    f"{source}: blocks.{slot}: output '{name}' is also produced by '{providers[name][0]}'; two blocks cannot feed the same signal"
                )
            providers[name] = (slot, port)

    sizes = {n: p.size() for n, (_, p) in providers.items() if p.get_data_type() == PortDataType.kVectorValued}
    fall = scenario.fall
    telemetry = builder.AddSystem(
        Telemetry(
            plant,
            model,
            fall.check_period,
            fall.pelvis_height,
            sizes,
            launch_height=fall.max_pelvis_height,
            launch_foot_height=fall.max_foot_height,
        )
    )

    for slot, system in [*blocks.items(), ("telemetry", telemetry)]:
        optional = getattr(system, "optional_inputs", frozenset())
        for name, port in _inputs(system).items():
            if name in providers:
                builder.Connect(providers[name][1], port)
            elif name not in optional:
                raise ConfigError(
                    f"{source}: blocks.{slot}: input '{name}' has no block producing it; outputs available: {', '.join(sorted(providers))}"
                )
        if hasattr(system, "set_connected_inputs"):
            system.set_connected_inputs({name for name in _inputs(system) if name in providers})
    _connect_plant_inputs(builder, plant, providers)

    drawn = scenario.visualization
    for view, suffix, period in ((meshcat, "", view_period or drawn.publish_period), (recorder, "_recorder", drawn.publish_period)):
        if view is not None:
            _add_views(builder, view, plant, scene_graph, model, environment, blocks, suffix, period, drawn)

    diagram = builder.Build()
    diagram.set_name(scenario.name or Path(source).stem)
    return BuiltDiagram(diagram, plant, model, telemetry, blocks, balls, meshcat, scenario, environment)


def _connect_plant_inputs(builder: DiagramBuilder, plant: MultibodyPlant, providers: dict[str, tuple[str, OutputPort]]) -> None:
    generalized = {name: provider for name, provider in sorted(providers.items()) if name.endswith(GENERALIZED_FORCE_SUFFIX)}
    ports = [port for _, port in generalized.values()]
    if len(ports) > 1:
        adder = builder.AddSystem(Adder(len(ports), plant.num_velocities()))
        adder.set_name("generalized_force_sum")
        for i, port in enumerate(ports):
            builder.Connect(port, adder.get_input_port(i))
        builder.Connect(adder.get_output_port(), plant.get_applied_generalized_force_input_port())
    elif ports:
        builder.Connect(ports[0], plant.get_applied_generalized_force_input_port())
    spatial = providers.get("applied_spatial_force")
    if spatial is not None and spatial[0] not in {slot for slot, _ in generalized.values()}:
        builder.Connect(spatial[1], plant.get_applied_spatial_force_input_port())


def _add_views(
    builder: DiagramBuilder,
    meshcat: Meshcat,
    plant: MultibodyPlant,
    scene_graph: SceneGraph,
    model: CharacterModel,
    environment: Environment,
    blocks: dict[str, System],
    suffix: str,
    period: float,
    config: VisualizationConfig,
) -> None:
    """The character, the water and the follow camera in ``meshcat`` (system names end in ``suffix``).

    From Drake's ``VisualizationConfig``: the illustration and proximity geometry with their
    colours, alpha sliders and deletion on initialization, and contact forces (``publish_inertia``
    is refused when the scenario loads; ``lcm_bus`` and ``enable_meshcat_creation`` do not apply:
    hydrowalk makes its own Meshcat and uses no LCM).
    """
    from hydrowalk.viz.follow_camera import FollowCamera

    meshcat.Delete()
    meshcat.SetProperty("/Grid", "visible", False)
    meshcat.SetProperty("/Axes", "visible", False)
    common = {"publish_period": period, "delete_on_initialization_event": config.delete_on_initialization_event, "enable_alpha_slider": config.enable_alpha_sliders}
    if config.publish_illustration:
        params = MeshcatVisualizerParams(role=Role.kIllustration, prefix="scene", default_color=config.default_illustration_color, **common)
        MeshcatVisualizer.AddToBuilder(builder, scene_graph, meshcat, params).set_name(f"meshcat_visualizer{suffix}")
    if config.publish_proximity:
        color = config.default_proximity_color
        params = MeshcatVisualizerParams(
            role=Role.kProximity, prefix="proximity", default_color=Rgba(color.r(), color.g(), color.b(), config.initial_proximity_alpha), **common
        )
        MeshcatVisualizer.AddToBuilder(builder, scene_graph, meshcat, params).set_name(f"meshcat_proximity{suffix}")
    if config.publish_contacts:
        ContactVisualizer.AddToBuilder(builder, plant, meshcat, ContactVisualizerParams(publish_period=period)).set_name(f"meshcat_contacts{suffix}")
    water = _add_water_visual(builder, meshcat, environment, blocks)
    if water is not None:
        water.set_name(f"water_visual{suffix}")
    camera = builder.AddSystem(FollowCamera(meshcat, model.root.index(), environment, period))
    camera.set_name(f"follow_camera{suffix}")
    builder.Connect(plant.get_body_poses_output_port(), camera.get_input_port())


def _add_water_visual(builder: DiagramBuilder, meshcat: Meshcat, environment: Environment, blocks: dict[str, System]) -> System | None:
    try:
        from hydrowalk.viz.water import add_water_visual
    except ImportError:
        return None
    liquid = next((s for s in blocks.values() if "applied_spatial_force" in _outputs(s) and "immersed_volume" in _outputs(s)), None)
    return add_water_visual(builder, meshcat, environment, liquid)
