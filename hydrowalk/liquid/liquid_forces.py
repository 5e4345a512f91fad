"""LiquidForces block: buoyancy and drag of a liquid with a free surface (paper section 4).

Buoyancy F_B = rho g V_i acts at the centre of buoyancy of each body's immersed part
(exact plane cuts of its volume shapes, ``hydrowalk.liquid.immersion``). Drag
F_D = 1/2 rho v^2 A_n Cd mu acts on every wet surface element that faces the flow
(``hydrowalk.liquid.surface_elements``), v relative to the liquid's current. The
equations, conventions and measured cost are in docs/LIQUID.md.

The block works on any MultibodyPlant: ``add_liquid`` chooses bodies by model
instance or name and reads their volume from the SceneGraph
(``hydrowalk.liquid.scene_geometry``); in a hydrowalk diagram the character's own
volume shapes are the default.
"""

import dataclasses
import math
from collections.abc import Iterable, Mapping, Sequence
from typing import Any, Optional

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import SceneGraph
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialForce, SpatialVelocity
from pydrake.multibody.plant import ExternallyAppliedSpatialForce, MultibodyPlant
from pydrake.multibody.tree import BodyIndex, ModelInstanceIndex, RigidBody
from pydrake.systems.framework import BasicVector, Context, DiagramBuilder, LeafSystem, ValueProducer

from hydrowalk._jit import njit
from hydrowalk.body_kinematics import KINEMATICS_SIZE, gather_kinematics, kinematics_from_lists
from hydrowalk.build_context import BuildContext
from hydrowalk.errors import ConfigError
from hydrowalk.geometry import Shape, bounding_radius
from hydrowalk.liquid.immersion import pack_shapes, quadrature_rule
from hydrowalk.liquid.kernel import BODY_SIZE, ELEMENT_ROWS, OUT_SIZE, STEP_SIZE, evaluate
from hydrowalk.liquid.medium import Liquid
from hydrowalk.liquid.scene_geometry import ROLES, plant_volumes
from hydrowalk.liquid.surface import LiquidTimeline, check_liquid
from hydrowalk.liquid.surface_elements import SurfaceElements, sample_body
from hydrowalk.model.tree import PlantTree
from hydrowalk.ports import ConnectedInputs
from hydrowalk.registry import REGISTRY


@dataclasses.dataclass
class LiquidBodyOptions:
    """Options of one body that replace the block's own (null: the block's value)."""

    element_size: Optional[float] = None  # noqa: UP045 - typing.Optional is what yaml_load_typed reads
    """Edge length of this body's drag elements [m]; allowed 0.002 to 0.5. Default null."""
    drag_coefficient: Optional[float] = None  # noqa: UP045
    """Drag coefficient Cd of this body's elements [-]; allowed >= 0. Default null."""


@dataclasses.dataclass
class LiquidForces:
    """Buoyancy and per-element drag of the environment's liquid on the chosen bodies (default: every body of the character)."""

    element_size: float = 0.02
    """Edge length of the drag surface elements [m] (paper: 2 cm). Default 0.02; allowed 0.002 to 0.5."""
    drag_coefficient: float = 1.0
    """Drag coefficient Cd of every element [-] (paper: 1.0, "average value for a man"). Default 1.0."""
    buoyancy: bool = True
    """Apply buoyancy (off for ablations). Default true."""
    drag: bool = True
    """Apply drag (off for ablations). Default true."""
    cap_quadrature_order: int = 8
    """Gauss-Legendre nodes per smooth piece when integrating a capsule's hemispherical cap [-]. Default 8."""
    geometry: str = "character"
    """Where each body's volume comes from: ``character`` (the character file's volume shapes) or the
    SceneGraph geometry of a role: ``proximity``, ``illustration``, ``perception``, or ``marked``
    (geometries whose property (hydrowalk, volume) is True). Default character."""
    model_instances: list[str] = dataclasses.field(default_factory=list)
    """Model instances whose bodies feel the liquid (SceneGraph geometry only); empty: the character's. Default []."""
    bodies: list[str] = dataclasses.field(default_factory=list)
    """Bodies that feel the liquid, by name (``instance::name`` where ambiguous); empty: all. Default []."""
    body_options: dict[str, LiquidBodyOptions] = dataclasses.field(default_factory=dict)
    """Per-body element size and drag coefficient, by body name. Default {}."""
    update_period: float = 0.0
    """Hold the forces for this period [s]: evaluated at its multiples and held between them (zero-order
    hold; 0.001 is the controller's 1 kHz); 0 evaluates them at every plant step. Default 0; allowed 0 to 0.1."""


@dataclasses.dataclass
class LiquidForcesResult:
    """What one evaluation computed (the system's cache entry)."""

    table: np.ndarray
    """Per-body results, kernel layout (``kernel.OUT_SIZE`` columns)."""
    finite: bool = True
    """False when the poses, velocities or liquid parameters were not finite (then all forces are zero)."""
    liquid_state: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(3))
    """[height parameter, density, viscosity] used."""
    body_indices: list = dataclasses.field(default_factory=list)
    """BodyIndex of each row of ``table``."""
    sample_time: float = -math.inf
    """Time [s] at which ``table`` was evaluated (differs from the context's time while held)."""

    def __post_init__(self) -> None:
        # Views of each body's spatial force [torque, force] in ``table``, and one force object
        # per body owned by this result (so evaluations in other contexts never alter it).
        self.rows = [self.table[b, 0:6] for b in range(len(self.table))]
        self.force_objects = []
        for index in self.body_indices:
            force = ExternallyAppliedSpatialForce()
            force.body_index = index
            force.p_BoBq_B = np.zeros(3)
            self.force_objects.append(force)
        self._forces: list | None = None

    def __deepcopy__(self, memo: dict) -> "LiquidForcesResult":
        # Contexts are cloned by deep copy: rebuild the views and force objects for the copy.
        return LiquidForcesResult(self.table.copy(), self.finite, self.liquid_state.copy(), list(self.body_indices), self.sample_time)

    @property
    def forces(self) -> list:
        """ExternallyAppliedSpatialForce for every body on which a force acts, built from ``table``
        when first asked for after a change (the generalized-force path never builds them)."""
        if self._forces is None:
            forces = []
            if self.finite:
                rows, force_objects = self.rows, self.force_objects
                for b, acts in enumerate(self.table[:, 21].tolist()):
                    if acts:
                        force = force_objects[b]
                        force.F_Bq_W = SpatialForce(rows[b])
                        forces.append(force)
            self._forces = forces
        return self._forces

    def changed(self) -> None:
        """Mark ``table`` and ``finite`` as changed (the force objects are rebuilt when next asked for)."""
        self._forces = None


_HELD_HEADER = 5
"""Entries of the held sample before its table: sample time, finite flag, [H, density, viscosity]."""


class LiquidForcesSystem(ConnectedInputs, LeafSystem):
    """Buoyancy and drag of a liquid with a free surface on bodies of a MultibodyPlant.

    .. pydrake_system::

        name: LiquidForcesSystem
        input_ports:
        - body_poses
        - body_spatial_velocities
        - body_kinematics (optional)
        - liquid_parameters (optional)
        output_ports:
        - liquid_generalized_force
        - applied_spatial_force
        - immersed_volume
        - buoyancy_force
        - buoyancy_center
        - drag_force
        - drag_torque_about_parent
        - drag_power
        - surface_height_at_root
        - liquid_state
        - input_not_finite

    Inputs: ``body_poses`` and ``body_spatial_velocities`` are the plant's outputs of the
    same names; where ``body_kinematics`` (``hydrowalk.body_kinematics``: the same poses and
    velocities as one vector) is connected, it is read instead of them. ``liquid_parameters`` (optional, 3) = [height parameter H (m), density
    (kg/m^3), viscosity factor mu (-)]; when connected it replaces the environment's values
    and its schedule. H is the surface height above the floor for a constant-depth liquid;
    with a depth profile, the profile is shifted by H - liquid.height (so H = liquid.height
    reproduces the profile), and the surface never goes below the floor. Negative density or
    viscosity count as 0.

    Outputs: ``liquid_generalized_force`` (nv of the plant: J^T F of buoyancy plus drag on
    every body, for the plant's ``applied_generalized_force`` input, computed by one backward
    pass over the plant's tree, ``hydrowalk.model.tree``; declared where the plant's joints are
    all of the types that module supports). Per body in the order of ``volumes`` (vectors
    flattened body by body, world frame): ``applied_spatial_force`` (list of ExternallyAppliedSpatialForce for the
    plant's input of that name: buoyancy plus drag, about the body origin, only for
    bodies that feel the liquid); ``immersed_volume`` (nb, m^3); ``buoyancy_force`` (3 nb, N);
    ``buoyancy_center`` (3 nb, m, the body origin when dry); ``drag_force`` (3 nb, N);
    ``drag_torque_about_parent`` (3 nb, N m: the torque of the drag about the origin of the
    body's parent joint, about its own origin for the floating base: the paper's f_drag
    term); ``drag_power`` (1, W: total power of the drag in the liquid's rest frame, <= 0);
    ``surface_height_at_root`` (1, m: surface height above the floor under the first body);
    ``liquid_state`` (3: [H, density, viscosity] in force now, depends on time and the
    input only); ``input_not_finite`` (1: 1.0 when a pose, velocity or liquid parameter was
    NaN or infinite; every force output is then zero, so NaN never reaches the plant, and
    ``surface_height_at_root`` is the surface at x = 0). Where the liquid is nowhere above
    the floor (a dry environment) the plant is not read at all: every output is zero.

    Everything is computed once per context change in one cache entry; every output
    reads it. With ``update_period`` > 0 the forces are evaluated at the multiples of the
    period and held in discrete state between them (every output but ``liquid_state`` is
    then the held sample): the plant steps in between do not read the plant's poses or
    build force objects.
    """

    def __init__(
        self,
        plant: MultibodyPlant,
        volumes: Mapping[RigidBody | BodyIndex, Sequence[Shape]],
        liquid: Liquid,
        config: LiquidForces | None = None,
        where: str = "LiquidForces",
        body_options: Mapping[str, LiquidBodyOptions] | None = None,
        tree: PlantTree | None = None,
    ) -> None:
        LeafSystem.__init__(self)
        config = config or LiquidForces()
        self._check_config(config, where)
        check_liquid(liquid, where)
        if not plant.is_finalized():
            raise ConfigError(f"{where}: the plant must be finalized before building LiquidForcesSystem")
        if not volumes:
            raise ConfigError(f"{where}: no bodies given; pass at least one body with its volume shapes")
        self._config = config
        self._timeline = LiquidTimeline(liquid)
        self._current = np.asarray(liquid.current, float)
        self._gravity = np.asarray(plant.gravity_field().gravity_vector(), float)

        bodies = [plant.get_body(key) if isinstance(key, BodyIndex) else key for key in volumes]
        shapes_per_body = [list(volumes[key]) for key in volumes]
        for body, shapes in zip(bodies, shapes_per_body, strict=True):
            if not shapes:
                raise ConfigError(
                    f"{where}: body {body.name()!r} has no volume shapes; give every body in the liquid at least one shape"
                )
        self.body_indices = [body.index() for body in bodies]
        self.body_names = [body.name() for body in bodies]
        self._rows = np.array([int(i) for i in self.body_indices], dtype=np.int64)
        self._num_bodies = nb = len(bodies)
        # Each evaluation's poses and velocities, read from ``body_kinematics`` (the kernel keeps no reference).
        self._pose_buffer = np.zeros((nb, 3, 4))
        self._velocity_buffer = np.zeros((nb, 6))
        self._tree: PlantTree | None = tree
        if tree is None:
            try:
                self._tree = PlantTree(plant)
            except ConfigError:  # a joint the kernels do not know: the generalized force comes from Drake
                pass
        # Work arrays of the generalized force: every plant body's spatial force, and its kinematics
        # when read from the lists.
        self._body_forces = np.zeros((plant.num_bodies(), 6))
        self._list_kinematics = np.zeros((plant.num_bodies(), KINEMATICS_SIZE))
        options = dict(config.body_options if body_options is None else body_options)
        self._check_body_options(options, self.body_names, where)
        self._pack(plant, bodies, shapes_per_body, config, options)

        # Ports.
        self._poses_port = self.DeclareAbstractInputPort("body_poses", AbstractValue.Make([RigidTransform()]))
        self._velocities_port = self.DeclareAbstractInputPort(
            "body_spatial_velocities", AbstractValue.Make([SpatialVelocity()])
        )
        self._kinematics_port = self.DeclareVectorInputPort("body_kinematics", KINEMATICS_SIZE * plant.num_bodies())
        self._parameters_port = self.DeclareVectorInputPort("liquid_parameters", BasicVector(3))
        self.optional_inputs = frozenset({"liquid_parameters", "body_kinematics"})
        """Inputs the diagram builder may leave unconnected."""
        parameter_tickets = {self._parameters_port.ticket()}
        if self._timeline.varies_in_time:
            parameter_tickets.add(self.time_ticket())
        result_prerequisites = {
            self._poses_port.ticket(),
            self._velocities_port.ticket(),
            self._kinematics_port.ticket(),
            *parameter_tickets,
        }
        self._period = float(config.update_period)
        if self._period > 0.0:
            # Held sample: [sample time, finite (1/0), H, density, viscosity, table row by row].
            held = np.zeros(_HELD_HEADER + nb * OUT_SIZE)
            held[0] = -math.inf
            self._held = self.DeclareDiscreteState(held)
            self.DeclarePeriodicDiscreteUpdateEvent(self._period, 0.0, self._store_sample)
            result_prerequisites |= {self.discrete_state_ticket(self._held), self.time_ticket()}
        self._cache = self.DeclareCacheEntry(
            "liquid forces and per-body results",
            ValueProducer(allocate=lambda: AbstractValue.Make(self._empty_result()), calc=self._calc_result),
            prerequisites_of_calc=result_prerequisites,
        )
        result_ticket = {self._cache.ticket()}
        if self._tree is not None:
            self.DeclareVectorOutputPort(
                "liquid_generalized_force",
                plant.num_velocities(),
                self._output_generalized_force,
                prerequisites_of_calc={*result_ticket, self._kinematics_port.ticket(), self._poses_port.ticket(), self._velocities_port.ticket()},
            )
        force_template = ExternallyAppliedSpatialForce()
        force_template.body_index = self.body_indices[0]
        force_template.p_BoBq_B = np.zeros(3)
        force_template.F_Bq_W = SpatialForce(np.zeros(6))
        self.DeclareAbstractOutputPort(
            "applied_spatial_force",
            lambda: AbstractValue.Make([force_template]),
            self._output_forces,
            prerequisites_of_calc=result_ticket,
        )
        for name, size, columns in (
            ("immersed_volume", nb, slice(6, 7)),
            ("buoyancy_force", 3 * nb, slice(7, 10)),
            ("buoyancy_center", 3 * nb, slice(16, 19)),
            ("drag_force", 3 * nb, slice(10, 13)),
            ("drag_torque_about_parent", 3 * nb, slice(13, 16)),
        ):
            self.DeclareVectorOutputPort(name, size, self._column_output(columns), prerequisites_of_calc=result_ticket)
        self.DeclareVectorOutputPort("drag_power", 1, self._output_drag_power, prerequisites_of_calc=result_ticket)
        self.DeclareVectorOutputPort(
            "surface_height_at_root", 1, self._output_root_height, prerequisites_of_calc=result_ticket
        )
        self.DeclareVectorOutputPort(
            "liquid_state", 3, self._output_liquid_state, prerequisites_of_calc=parameter_tickets
        )
        self.DeclareVectorOutputPort(
            "input_not_finite", 1, self._output_not_finite, prerequisites_of_calc=result_ticket
        )

    # ----- construction helpers -------------------------------------------------------

    @staticmethod
    def _check_config(config: LiquidForces, where: str) -> None:
        def number(key: str, value: float, low: float, high: float = math.inf) -> None:
            if (
                isinstance(value, bool)
                or not isinstance(value, (int, float))
                or not math.isfinite(value)
                or not low <= value <= high
            ):
                raise ConfigError(f"{where}: {key}: {value!r} must be a number in [{low}, {high}]")

        number("element_size", config.element_size, 0.002, 0.5)
        number("drag_coefficient", config.drag_coefficient, 0.0)
        if config.geometry not in ("character", *ROLES):
            raise ConfigError(f"{where}: geometry: {config.geometry!r}; allowed: character, {', '.join(ROLES)}")
        number("update_period", config.update_period, 0.0, 0.1)
        if (
            isinstance(config.cap_quadrature_order, bool)
            or not isinstance(config.cap_quadrature_order, int)
            or not 2 <= config.cap_quadrature_order <= 64
        ):
            raise ConfigError(
                f"{where}: cap_quadrature_order: {config.cap_quadrature_order!r} must be an integer in [2, 64]"
            )

    @staticmethod
    def _check_body_options(options: Mapping[str, LiquidBodyOptions], names: list[str], where: str) -> None:
        for name, option in options.items():
            key = f"body_options.{name}"
            if name not in names:
                raise ConfigError(f"{where}: {key}: no such body in the liquid; bodies: {', '.join(names)}")
            for field, low, high in (("element_size", 0.002, 0.5), ("drag_coefficient", 0.0, math.inf)):
                value = getattr(option, field)
                if value is not None and (
                    isinstance(value, bool) or not isinstance(value, (int, float)) or not low <= value <= high
                ):
                    raise ConfigError(f"{where}: {key}.{field}: {value!r} must be null or a number in [{low}, {high}]")

    def _pack(
        self,
        plant: MultibodyPlant,
        bodies: list[RigidBody],
        shapes_per_body: list[list[Shape]],
        config: LiquidForces,
        options: Mapping[str, LiquidBodyOptions],
    ) -> None:
        nb = len(bodies)
        parent_joint_origin = {}
        for joint_index in plant.GetJointIndices():
            joint = plant.get_joint(joint_index)
            parent_joint_origin[int(joint.child_body().index())] = (
                joint.frame_on_child().GetFixedPoseInBodyFrame().translation()
            )
        self._bodies = np.zeros((nb, BODY_SIZE))
        element_parts: list[SurfaceElements] = []
        shape_rows = []
        element_start = [0]
        shape_start = [0]
        for b, (body, shapes) in enumerate(zip(bodies, shapes_per_body, strict=True)):
            spheres = [bounding_radius(s) for s in shapes]
            lo = np.min([c - r for c, r in spheres], axis=0)
            hi = np.max([c + r for c, r in spheres], axis=0)
            centre = 0.5 * (lo + hi)
            self._bodies[b, 0:3] = centre
            self._bodies[b, 3] = max(float(np.linalg.norm(c - centre)) + r for c, r in spheres) * (1 + 1e-9) + 1e-9
            self._bodies[b, 4:7] = parent_joint_origin.get(int(body.index()), np.zeros(3))
            option = options.get(body.name(), LiquidBodyOptions())
            size = config.element_size if option.element_size is None else option.element_size
            elements = sample_body(shapes, size)
            element_parts.append(elements)
            element_start.append(element_start[-1] + len(elements))
            rows = pack_shapes(shapes, b)
            shape_rows.append(rows)
            shape_start.append(shape_start[-1] + len(rows))
        elements = SurfaceElements.concatenate(element_parts)
        self.elements_per_body = [len(e) for e in element_parts]
        self._elements = np.zeros((ELEMENT_ROWS, len(elements)))
        self._elements[0:3] = elements.centres.T
        self._elements[3:6] = (elements.normals * elements.areas[:, None]).T
        # Drag is linear in Cd a: a body's own Cd scales its elements' areas (the block's Cd is then 1).
        coefficients = [options.get(body.name(), LiquidBodyOptions()).drag_coefficient for body in bodies]
        self._drag_scale = np.ones(nb)
        drag_coefficient = config.drag_coefficient
        if any(c is not None for c in coefficients):
            self._drag_scale = np.array([config.drag_coefficient if c is None else c for c in coefficients], float)
            for b in range(nb):
                self._elements[3:6, element_start[b] : element_start[b + 1]] *= self._drag_scale[b]
            drag_coefficient = 1.0
        self._element_start = np.asarray(element_start, dtype=np.int64)
        self._shapes = np.ascontiguousarray(np.concatenate(shape_rows))
        self._shape_start = np.asarray(shape_start, dtype=np.int64)
        self._nodes, self._weights = quadrature_rule(config.cap_quadrature_order)
        self._profile = np.ascontiguousarray(self._timeline.profile)
        self._highest_knot = float(self._profile[:, 1].max())
        self._reference_height = self._timeline.reference_height
        self._step = np.zeros(STEP_SIZE)
        self._step[3] = drag_coefficient
        self._step[4:7] = self._current
        self._step[7:10] = self._gravity
        self._step[10] = 1.0 if config.buoyancy else 0.0
        self._step[11] = 1.0 if config.drag else 0.0

    @property
    def num_elements(self) -> int:
        """Number of drag surface elements over all bodies."""
        return self._elements.shape[1]

    def surface_elements(self, body: int) -> SurfaceElements:
        """Drag elements of body number ``body`` (position in ``volumes``), body frame."""
        cols = slice(self._element_start[body], self._element_start[body + 1])
        scaled = self._elements[3:6, cols].T
        if self._drag_scale[body] not in (0.0, 1.0):
            scaled = scaled / self._drag_scale[body]
        areas = np.linalg.norm(scaled, axis=1)
        return SurfaceElements(self._elements[0:3, cols].T.copy(), scaled / areas[:, None], areas)

    def parent_joint_origin(self, body: int) -> np.ndarray:
        """Origin of the parent joint of body number ``body`` in its body frame [m]."""
        return self._bodies[body, 4:7].copy()

    def _empty_result(self) -> LiquidForcesResult:
        return LiquidForcesResult(np.zeros((self._num_bodies, OUT_SIZE)), body_indices=list(self.body_indices))

    # ----- per-step evaluation --------------------------------------------------------

    def _liquid_state(self, context: Context) -> tuple[float, float, float, bool]:
        if self.has_input(self._parameters_port, context):
            height, density, viscosity = self._parameters_port.Eval(context)
            finite = math.isfinite(height) and math.isfinite(density) and math.isfinite(viscosity)
            return float(height), max(0.0, float(density)), max(0.0, float(viscosity)), finite
        height, density, viscosity = self._timeline.state_at(context.get_time())
        return height, density, viscosity, True

    def _calc_result(self, context: Context, value: AbstractValue) -> None:
        result: LiquidForcesResult = value.get_mutable_value()
        if self._period > 0.0:
            held = context.get_discrete_state(self._held).get_value()
            # A sample is held until the next multiple of the period (1 ns of slack for the event times' rounding).
            if context.get_time() < held[0] + self._period - 1e-9:
                self._restore_sample(held, result)
                return
        result.sample_time = context.get_time()
        self._calc_fresh(context, result)

    def _store_sample(self, context: Context, discrete_state: Any) -> None:
        result = self._cache.Eval(context)
        held = discrete_state.get_mutable_vector(self._held).get_mutable_value()
        held[0] = result.sample_time
        held[1] = 1.0 if result.finite else 0.0
        held[2:_HELD_HEADER] = result.liquid_state
        held[_HELD_HEADER:] = result.table.ravel()

    def _restore_sample(self, held: np.ndarray, result: LiquidForcesResult) -> None:
        table = held[_HELD_HEADER:].reshape(result.table.shape)
        finite = bool(held[1])
        if result.sample_time == held[0] and result.finite == finite and np.array_equal(result.table, table):
            return  # this cache value already holds the sample and its force objects
        result.sample_time = float(held[0])
        result.finite = finite
        result.liquid_state[:] = held[2:_HELD_HEADER]
        result.table[:] = table
        result.changed()

    def _calc_fresh(self, context: Context, result: LiquidForcesResult) -> None:
        height, density, viscosity, finite = self._liquid_state(context)
        state = result.liquid_state
        state[0], state[1], state[2] = height, density, viscosity
        table = result.table
        offset = height - self._reference_height
        if not finite:
            table[:] = 0.0
            result.changed()
            result.finite = False
            return
        if self._highest_knot + offset <= 0.0:
            # Dry everywhere: no need to read the plant.
            table[:] = 0.0
            result.changed()
            result.finite = True
            return
        if self.has_input(self._kinematics_port, context):
            poses, velocities = self._pose_buffer, self._velocity_buffer
            gather_kinematics(self._kinematics_port.Eval(context), self._rows, poses, velocities)
        else:
            poses, velocities = kinematics_from_lists(self._poses_port.Eval(context), self._velocities_port.Eval(context), self._rows)
        step = self._step
        step[0], step[1], step[2] = offset, density, viscosity
        result.finite = evaluate(
            poses,
            velocities,
            step,
            self._profile,
            self._bodies,
            self._elements,
            self._element_start,
            self._shapes,
            self._shape_start,
            self._nodes,
            self._weights,
            table,
        )
        if not result.finite:
            table[:, 20] = float(self._timeline.surface(0.0, height))
        result.changed()

    def result(self, context: Context) -> LiquidForcesResult:
        """The cached evaluation for ``context`` (computed if out of date)."""
        return self._cache.Eval(context)

    def _output_generalized_force(self, context: Context, output: BasicVector) -> None:
        tau = output.get_mutable_value()
        result = self._cache.Eval(context)
        if not result.finite or scatter_forces(result.table, self._rows, self._body_forces) == 0:
            tau[:] = 0.0
            return
        # The forces (held or fresh) at the bodies' current poses, as the spatial-force output acts.
        if self.has_input(self._kinematics_port, context):
            kinematics = self._kinematics_port.Eval(context)
        else:
            poses, velocities = kinematics_from_lists(self._poses_port.Eval(context), self._velocities_port.Eval(context))
            kinematics = self._list_kinematics
            kinematics[:, 0:12] = poses.reshape(-1, 12)
            kinematics[:, 12:18] = velocities
        self._tree.generalized_force(kinematics, self._body_forces, tau)

    def _output_forces(self, context: Context, output: AbstractValue) -> None:
        output.set_value(self._cache.Eval(context).forces)

    def _column_output(self, columns: slice) -> Any:
        def calc(context: Context, output: BasicVector) -> None:
            output.SetFromVector(self._cache.Eval(context).table[:, columns].ravel())

        return calc

    def _output_drag_power(self, context: Context, output: BasicVector) -> None:
        output.SetAtIndex(0, float(self._cache.Eval(context).table[:, 19].sum()))

    def _output_root_height(self, context: Context, output: BasicVector) -> None:
        output.SetAtIndex(0, float(self._cache.Eval(context).table[0, 20]))

    def _output_liquid_state(self, context: Context, output: BasicVector) -> None:
        height, density, viscosity, _ = self._liquid_state(context)
        output.SetFromVector([height, density, viscosity])

    def _output_not_finite(self, context: Context, output: BasicVector) -> None:
        output.SetAtIndex(0, 0.0 if self._cache.Eval(context).finite else 1.0)


@njit
def scatter_forces(table: np.ndarray, rows: np.ndarray, forces: np.ndarray) -> int:
    """``forces`` (plant bodies x 6) = each body's spatial force [torque, force] of ``table`` (kernel
    layout) in its plant row ``rows[b]`` where the force acts (column 21), zero elsewhere; returns
    the number of bodies on which a force acts."""
    forces[:, :] = 0.0
    acting = 0
    for b in range(rows.shape[0]):
        if table[b, 21] != 0.0:
            acting += 1
            for a in range(6):
                forces[rows[b], a] = table[b, a]
    return acting


def make_liquid_forces(config: LiquidForces, ctx: BuildContext) -> LiquidForcesSystem:
    """The block for the bodies chosen by ``config`` (default: the character in ``ctx.model``) and
    the liquid of ``ctx.environment``."""
    where = f"{ctx.source}: blocks.{ctx.slot}" if ctx.slot else ctx.source
    LiquidForcesSystem._check_config(config, where)
    if config.geometry == "character":
        if config.model_instances:
            raise ConfigError(f"{where}: model_instances: needs geometry: proximity, illustration or perception (the character file has one instance)")
        names = [body.name for body in ctx.model.spec.bodies]
        for name in config.bodies:
            if name not in names:
                raise ConfigError(f"{where}: bodies: {name!r} is not a body of the character; bodies: {', '.join(names)}")
        chosen = [body for body in ctx.model.spec.bodies if not config.bodies or body.name in config.bodies]
        volumes = {ctx.model.bodies[body.name]: body.volume for body in chosen}
    else:
        instances = config.model_instances or [ctx.plant.GetModelInstanceName(ctx.model.instance)]
        try:
            volumes = plant_volumes(ctx.plant, ctx.scene_graph, instances, config.bodies, config.geometry)
        except ConfigError as error:
            raise ConfigError(f"{where}: {error}") from None
    system = LiquidForcesSystem(ctx.plant, volumes, ctx.environment.liquid, config, where, tree=ctx.tree)
    if ctx.slot:
        system.set_name(ctx.slot)
    return system


def add_liquid(
    builder: DiagramBuilder,
    plant: MultibodyPlant,
    scene_graph: SceneGraph,
    liquid: Liquid,
    config: LiquidForces | None = None,
    *,
    model_instances: Iterable[str | ModelInstanceIndex] = (),
    bodies: Iterable[str] = (),
    role: str = "proximity",
    shapes: Mapping[str, Sequence[Shape]] | None = None,
    body_options: Mapping[str, LiquidBodyOptions] | None = None,
    connect_forces: bool = True,
) -> LiquidForcesSystem:
    """Add buoyancy and drag of ``liquid`` on bodies of a finalized ``plant`` to ``builder``.

    Bodies are those of ``model_instances`` (all when empty), or only those named in
    ``bodies``; each body's volume is ``shapes[name]`` where given, else its SceneGraph
    geometry of ``role``. The system reads the plant's ``body_poses`` and
    ``body_spatial_velocities`` and, with ``connect_forces``, drives its
    ``applied_spatial_force`` input (leave it off to combine with other forces yourself).
    """
    config = config or LiquidForces()
    volumes = plant_volumes(plant, scene_graph, model_instances, bodies, role, shapes)
    system = builder.AddSystem(LiquidForcesSystem(plant, volumes, liquid, config, body_options=body_options))
    system.set_name("liquid")
    builder.Connect(plant.get_body_poses_output_port(), system.GetInputPort("body_poses"))
    builder.Connect(plant.get_body_spatial_velocities_output_port(), system.GetInputPort("body_spatial_velocities"))
    if connect_forces:
        builder.Connect(system.GetOutputPort("applied_spatial_force"), plant.get_applied_spatial_force_input_port())
    return system


REGISTRY.add(LiquidForces, make_liquid_forces)
