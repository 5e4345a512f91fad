"""LiquidForces on any plant: volumes read from the SceneGraph (primitives, convex hulls, meshes),
bodies chosen by instance or name, per-body options, and the Bip read either way."""

import math
from pathlib import Path

import numpy as np
import pytest
from pydrake.geometry import Box as DrakeBox
from pydrake.geometry import CalcVolume
from pydrake.geometry import Capsule as DrakeCapsule
from pydrake.geometry import Convex as DrakeConvex
from pydrake.geometry import Cylinder as DrakeCylinder
from pydrake.geometry import Ellipsoid as DrakeEllipsoid
from pydrake.geometry import Mesh as DrakeMesh
from pydrake.geometry import Sphere as DrakeSphere
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, CoulombFriction
from pydrake.multibody.tree import SpatialInertia
from pydrake.systems.framework import DiagramBuilder

from hydrowalk.errors import ConfigError
from hydrowalk.geometry import Box, Mesh, contains
from hydrowalk.liquid.immersion import immersed_part
from hydrowalk.liquid.liquid_forces import LiquidBodyOptions, LiquidForces, LiquidForcesSystem, add_liquid
from hydrowalk.liquid.medium import Liquid
from hydrowalk.liquid.scene_geometry import plant_volumes, select_bodies
from hydrowalk.liquid.surface_elements import sample_shape, surface_area

BARGE_OBJ = Path(__file__).resolve().parents[1] / "hydrowalk" / "examples" / "models" / "barge.obj"


def _cube_obj(path: Path, half: float) -> Path:
    """A cube as an OBJ with quads (Drake triangulates for Mesh, hulls for Convex)."""
    corners = [(x, y, z) for z in (-half, half) for y in (-half, half) for x in (-half, half)]
    faces = [(1, 3, 4, 2), (5, 6, 8, 7), (1, 2, 6, 5), (3, 7, 8, 4), (1, 5, 7, 3), (2, 4, 8, 6)]
    path.write_text("".join(f"v {x} {y} {z}\n" for x, y, z in corners) + "".join("f " + " ".join(map(str, f)) + "\n" for f in faces))
    return path


def _tetrahedron(height: float = 0.3) -> Mesh:
    """Apex up at z = height, base triangle at z = 0 (outward winding)."""
    v = [[0.0, 0.0, height], [0.2, 0.0, 0.0], [-0.1, 0.17, 0.0], [-0.1, -0.17, 0.0]]
    return Mesh(vertices=v, faces=[[1, 3, 2], [0, 1, 2], [0, 2, 3], [0, 3, 1]])


def test_mesh_cut_matches_the_closed_form_of_a_tetrahedron():
    tet = _tetrahedron()
    total = tet.volume()
    assert total == pytest.approx(0.3 * (0.5 * 0.3 * 0.34) / 3, rel=1e-12)
    for d in (-0.1, 0.0, 0.05, 0.15, 0.29, 0.4):
        volume, _ = immersed_part(tet, [0, 0, 1], d)
        # Above the plane a similar tetrahedron of height (h - d): V(d) = V (1 - ((h - d) / h)^3).
        s = min(1.0, max(0.0, (0.3 - d) / 0.3))
        assert volume == pytest.approx(total * (1 - s**3), abs=1e-15), d


def test_mesh_cut_equals_the_box_cut_under_tilted_planes():
    mesh = Mesh(
        vertices=[[x, y, z] for z in (-0.3, 0.3) for y in (-0.5, 0.5) for x in (-1.0, 1.0)],
        faces=[[0, 2, 3], [0, 3, 1], [4, 5, 7], [4, 7, 6], [0, 1, 5], [0, 5, 4], [2, 6, 7], [2, 7, 3], [0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, 5]],
    )
    box = Box(size=[2.0, 1.0, 0.6])
    rng = np.random.default_rng(7)
    for _ in range(20):
        n = rng.normal(size=3)
        d = rng.uniform(-1.2, 1.2)
        vm, cm = immersed_part(mesh, n, d)
        vb, cb = immersed_part(box, n, d)
        assert vm == pytest.approx(vb, abs=1e-14)
        if vb > 1e-9:
            np.testing.assert_allclose(cm, cb, atol=1e-12)


def test_mesh_surface_elements_and_inside_test():
    tet = _tetrahedron()
    elements = sample_shape(tet, 0.02)
    assert elements.areas.sum() == pytest.approx(surface_area(tet), rel=1e-12)
    # A closed surface: the area-weighted normals sum to zero; centres lie on the faces (inside-test at 0.5).
    np.testing.assert_allclose((elements.normals * elements.areas[:, None]).sum(axis=0), 0.0, atol=1e-15)
    assert contains(tet, np.array([[0.0, 0.0, 0.1], [0.0, 0.0, 0.31], [0.3, 0.0, 0.05]])).tolist() == [True, False, False]


@pytest.fixture(scope="module")
def zoo(tmp_path_factory):
    """One free body per Drake shape, a second model instance, and a world geometry."""
    cube = _cube_obj(tmp_path_factory.mktemp("mesh") / "cube.obj", 0.1)
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 1e-3)
    zoo = plant.AddModelInstance("zoo")
    other = plant.AddModelInstance("other")
    pose = RigidTransform(RollPitchYaw(0.3, -0.2, 0.5), [0.01, -0.02, 0.03])
    shapes = {
        "sphere": DrakeSphere(0.1),
        "box": DrakeBox(0.2, 0.3, 0.1),
        "cylinder": DrakeCylinder(0.05, 0.3),
        "capsule": DrakeCapsule(0.05, 0.3),
        "ellipsoid": DrakeEllipsoid(0.1, 0.05, 0.2),
        "convex": DrakeConvex(str(cube)),
        "mesh": DrakeMesh(str(cube), 2.0),
        "barge": DrakeMesh(str(BARGE_OBJ)),
    }
    for name, shape in shapes.items():
        body = plant.AddRigidBody(name, zoo, SpatialInertia.SolidSphereWithDensity(1000.0, 0.1))
        plant.RegisterCollisionGeometry(body, pose, shape, f"{name}_collision", CoulombFriction(0.5, 0.5))
        plant.RegisterVisualGeometry(body, RigidTransform(), DrakeSphere(0.01), f"{name}_visual", [1, 1, 1, 1])
    twin = plant.AddRigidBody("sphere", other, SpatialInertia.SolidSphereWithDensity(1000.0, 0.1))
    plant.RegisterCollisionGeometry(twin, RigidTransform(), DrakeSphere(0.2), "twin", CoulombFriction(0.5, 0.5))
    plant.AddRigidBody("bare", other, SpatialInertia.SolidSphereWithDensity(1000.0, 0.1))
    plant.Finalize()
    return builder, plant, scene_graph, shapes, pose


def test_shapes_from_the_scene_graph_have_drakes_volumes(zoo):
    _, plant, scene_graph, shapes, pose = zoo
    volumes = plant_volumes(plant, scene_graph, ["zoo"])
    assert [b.name() for b in volumes] == list(shapes)
    for body, found in volumes.items():
        assert len(found) == 1
        assert found[0].volume() == pytest.approx(CalcVolume(shapes[body.name()]), rel=1e-12), body.name()
        # The volume's centroid sits where the geometry is posed (all shapes are symmetric about their origin).
        centre = found[0].centroid() if isinstance(found[0], Mesh) else immersed_part(found[0], [0, 0, 1], 10.0)[1]
        np.testing.assert_allclose(centre, pose.translation(), atol=1e-12)


def test_bodies_by_instance_and_name(zoo):
    _, plant, scene_graph, *_ = zoo
    assert [b.name() for b in select_bodies(plant, ["other"])] == ["sphere", "bare"]
    chosen = plant_volumes(plant, scene_graph, bodies=["other::sphere", "box"])
    assert [(plant.GetModelInstanceName(b.model_instance()), b.name()) for b in chosen] == [("other", "sphere"), ("zoo", "box")]
    # A body without geometry is skipped when chosen by instance, an error when named.
    assert [b.name() for b in plant_volumes(plant, scene_graph, ["other"])] == ["sphere"]
    with pytest.raises(ConfigError, match="'bare' has no proximity geometry"):
        plant_volumes(plant, scene_graph, bodies=["bare"])
    with pytest.raises(ConfigError, match="more than one body"):
        plant_volumes(plant, scene_graph, bodies=["sphere"])
    with pytest.raises(ConfigError, match="model instance 'nowhere'"):
        plant_volumes(plant, scene_graph, ["nowhere"])
    # The user's own shapes replace the geometry; the illustration role reads the visuals.
    own = plant_volumes(plant, scene_graph, bodies=["box"], shapes={"box": [Box(size=[1.0, 1.0, 1.0])]})
    assert next(iter(own.values()))[0].volume() == 1.0
    drawn = plant_volumes(plant, scene_graph, ["zoo"], role="illustration")
    assert all(s[0].volume() == pytest.approx(4 / 3 * math.pi * 0.01**3) for s in drawn.values())


def test_add_liquid_wires_a_users_plant_and_floats_it(zoo):
    builder, plant, scene_graph, *_ = zoo
    liquid = Liquid(height=3.0)
    system = add_liquid(builder, plant, scene_graph, liquid, model_instances=["zoo"], bodies=["barge"])
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    plant.SetFreeBodyPose(plant_context, plant.GetBodyByName("barge", plant.GetModelInstanceByName("zoo")), RigidTransform([0, 0, 1.5]))
    volume = system.GetOutputPort("immersed_volume").Eval(system.GetMyContextFromRoot(context))
    assert volume[0] == pytest.approx(1.2, rel=1e-12)  # the whole 2 x 1 x 0.6 m hull is under water
    forces = plant.get_applied_spatial_force_input_port().Eval(plant_context)
    assert len(forces) == 1 and forces[0].F_Bq_W.translational()[2] == pytest.approx(1000 * 9.81 * 1.2, rel=1e-12)


def test_per_body_drag_coefficient_scales_that_bodys_drag_only():
    from hydrowalk.geometry import Sphere
    from hydrowalk.liquid.rigs import free_body_rig

    shapes = [[Sphere(radius=0.1)], [Sphere(radius=0.1)]]
    liquid = Liquid(height=2.0, current=[0.7, 0.0, 0.0])
    rig = free_body_rig(shapes, liquid, LiquidForces(drag_coefficient=0.8), connect_forces=False)
    for b in range(2):
        rig.set_state(b, RigidTransform([3.0 * b, 0.0, 1.0]))
    plain = rig.output("drag_force").reshape(-1, 3)
    options = {"body_1": LiquidBodyOptions(drag_coefficient=2.0, element_size=None)}
    system = LiquidForcesSystem(rig.plant, dict(zip(rig.bodies, shapes, strict=True)), liquid, LiquidForces(drag_coefficient=0.8), body_options=options)
    context = system.CreateDefaultContext()
    system.GetInputPort("body_poses").FixValue(context, rig.plant.get_body_poses_output_port().Eval(rig.plant_context))
    system.GetInputPort("body_spatial_velocities").FixValue(context, rig.plant.get_body_spatial_velocities_output_port().Eval(rig.plant_context))
    drag = np.asarray(system.GetOutputPort("drag_force").Eval(context)).reshape(-1, 3)
    np.testing.assert_allclose(drag[0], plain[0], rtol=1e-14)
    np.testing.assert_allclose(drag[1], plain[1] * 2.0 / 0.8, rtol=1e-14)
    # Drag on projected area: 1/2 rho v^2 Cd (pi r^2) for the sphere, up to the elements' discretization.
    assert plain[0][0] == pytest.approx(0.5 * 1000 * 0.49 * 0.8 * math.pi * 0.01, rel=0.02)
    np.testing.assert_allclose(system.surface_elements(1).areas, rig.liquid.surface_elements(1).areas, rtol=1e-14)
    with pytest.raises(ConfigError, match=r"body_options\.nobody"):
        LiquidForcesSystem(rig.plant, dict(zip(rig.bodies, shapes, strict=True)), liquid, body_options={"nobody": LiquidBodyOptions()})
    with pytest.raises(ConfigError, match="drag_coefficient"):
        LiquidForcesSystem(rig.plant, dict(zip(rig.bodies, shapes, strict=True)), liquid, body_options={"body_0": LiquidBodyOptions(drag_coefficient=-1.0)})


def test_the_bip_read_from_its_scene_graph_feels_the_same_liquid():
    """The Bip's visuals (SDFormat, parsed by Drake) as the volume give the character-file path's
    buoyancy and drag up to the round-off of Drake's geometry poses."""
    from hydrowalk.builder import build_diagram
    from hydrowalk.environment import load_environment
    from hydrowalk.model.poses import set_start_state
    from hydrowalk.scenario import load_scenario

    env = load_environment("environments/water_1.0.yaml")
    results = []
    for geometry in ("character", "illustration"):
        scenario = load_scenario("diagrams/stand_in_water.yaml", [f"blocks: {{liquid: !LiquidForces {{geometry: {geometry}}}}}"])
        built = build_diagram(scenario, env)
        context = built.diagram.CreateDefaultContext()
        plant_context = built.plant.GetMyMutableContextFromRoot(context)
        set_start_state(built.plant, plant_context, built.model, "walking", 0.0, 0.4, 0.02, 0)
        liquid = built.blocks["liquid"]
        liquid_context = liquid.GetMyContextFromRoot(context)
        results.append({name: np.asarray(liquid.GetOutputPort(name).Eval(liquid_context)) for name in ("immersed_volume", "buoyancy_force", "drag_force")})
    character, illustration = results
    assert character["immersed_volume"].sum() > 0.02 and np.abs(character["drag_force"]).sum() > 1.0
    for name in character:
        np.testing.assert_allclose(illustration[name], character[name], rtol=1e-9, atol=1e-9)


def test_geometry_marked_by_a_property_chooses_the_volume():
    """("hydrowalk", "volume") False drops a geometry (overlapping contact spheres); role "marked"
    reads only the geometries where it is True, whatever their role."""
    from pydrake.geometry import GeometryInstance, IllustrationProperties, ProximityProperties

    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 1e-3)
    body = plant.AddRigidBody("foot", SpatialInertia.SolidSphereWithDensity(1000.0, 0.1))
    plant.RegisterCollisionGeometry(body, RigidTransform(), DrakeBox(0.2, 0.1, 0.05), "sole", CoulombFriction(0.5, 0.5))
    spike = ProximityProperties()
    spike.AddProperty("hydrowalk", "volume", False)
    spike.AddProperty("material", "coulomb_friction", CoulombFriction(0.5, 0.5))
    plant.RegisterCollisionGeometry(body, RigidTransform([0.1, 0, -0.025]), DrakeSphere(0.01), "spike", spike)
    hull = IllustrationProperties()
    hull.AddProperty("hydrowalk", "volume", True)
    instance = GeometryInstance(RigidTransform(), DrakeEllipsoid(0.12, 0.06, 0.04), "hull")
    instance.set_illustration_properties(hull)
    plant.Finalize()
    scene_graph.RegisterGeometry(plant.get_source_id(), plant.GetBodyFrameIdOrThrow(body.index()), instance)
    proximity = plant_volumes(plant, scene_graph, role="proximity")[body]
    assert [type(s).__name__ for s in proximity] == ["Box"]
    marked = plant_volumes(plant, scene_graph, role="marked")[body]
    assert [type(s).__name__ for s in marked] == ["Ellipsoid"] and marked[0].volume() == pytest.approx(CalcVolume(DrakeEllipsoid(0.12, 0.06, 0.04)))
