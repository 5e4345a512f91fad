"""Bodies and their solid shapes read from any MultibodyPlant's SceneGraph, for the liquid.

``plant_volumes`` picks bodies (by model instance and/or name) and turns each body's
geometries of one role into the liquid's volume shapes, in the body frame:

- Sphere, Box, Cylinder, Capsule, Ellipsoid: the same primitive, exactly (a cylinder
  or capsule becomes the segment between its end centres);
- Convex: the convex hull Drake computes for it, as a triangle mesh;
- Mesh: the file's triangles (OBJ through Drake's reader, scaled), which must form a
  closed, outward-wound surface; other formats use their convex hull;
- HalfSpace and other unbounded or unsupported shapes are reported by name.

The shapes of one body must not overlap (their buoyancy adds up), which is the usual
case for a body's collision geometry but not guaranteed: give a body's shapes
yourself (``shapes``), or mark geometries with the property ``("hydrowalk", "volume")``:
``False`` leaves a geometry out of the liquid's volume, and role ``marked`` reads only
the geometries (of any role) where it is ``True``.
"""

from collections.abc import Iterable, Mapping, Sequence

import numpy as np
from pydrake.geometry import Box as DrakeBox
from pydrake.geometry import Capsule as DrakeCapsule
from pydrake.geometry import Convex as DrakeConvex
from pydrake.geometry import Cylinder as DrakeCylinder
from pydrake.geometry import Ellipsoid as DrakeEllipsoid
from pydrake.geometry import Mesh as DrakeMesh
from pydrake.geometry import ReadObjToTriangleSurfaceMesh, Role, SceneGraph, SceneGraphInspector
from pydrake.geometry import Sphere as DrakeSphere
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex, RigidBody

from hydrowalk.errors import ConfigError
from hydrowalk.geometry import Box, Capsule, Cylinder, Ellipsoid, Mesh, Shape, Sphere

ROLES = {"proximity": Role.kProximity, "illustration": Role.kIllustration, "perception": Role.kPerception, "marked": None}
"""Geometry roles a body's volume can be read from (``marked``: geometries whose property
``(VOLUME_GROUP, VOLUME_PROPERTY)`` is True, in any role)."""
VOLUME_GROUP, VOLUME_PROPERTY = "hydrowalk", "volume"


def _segment(X: RigidTransform, length: float) -> tuple[list[float], list[float]]:
    half = 0.5 * length * X.rotation().matrix()[:, 2]
    p = X.translation()
    return list(p - half), list(p + half)


def _polygon_mesh_to_shape(mesh, X: RigidTransform) -> Mesh:
    vertices = [X.multiply(np.asarray(mesh.vertex(i), float)) for i in range(mesh.num_vertices())]
    faces = []
    for f in range(mesh.num_faces()):
        face = mesh.element(f)
        corners = [face.vertex(k) for k in range(face.num_vertices())]
        faces += [[corners[0], corners[k], corners[k + 1]] for k in range(1, len(corners) - 1)]
    return Mesh([list(map(float, v)) for v in vertices], faces)


def _triangle_mesh_to_shape(mesh, X: RigidTransform) -> Mesh:
    vertices = [list(map(float, X.multiply(np.asarray(mesh.vertex(i), float)))) for i in range(mesh.num_vertices())]
    faces = [[mesh.element(f).vertex(k) for k in range(3)] for f in range(mesh.num_triangles())]
    return Mesh(vertices, faces)


def shape_from_geometry(shape, X_BG: RigidTransform, name: str = "geometry") -> Shape:
    """The liquid's shape for a Drake shape posed at X_BG in the body frame."""
    rpy = list(RollPitchYaw(X_BG.rotation()).vector())
    centre = list(X_BG.translation())
    if isinstance(shape, DrakeSphere):
        return Sphere(center=centre, radius=shape.radius())
    if isinstance(shape, DrakeBox):
        return Box(center=centre, size=[shape.width(), shape.depth(), shape.height()], rpy=rpy)
    if isinstance(shape, DrakeEllipsoid):
        return Ellipsoid(center=centre, radii=[shape.a(), shape.b(), shape.c()], rpy=rpy)
    if isinstance(shape, DrakeCylinder):
        a, b = _segment(X_BG, shape.length())
        return Cylinder(a=a, b=b, radius=shape.radius())
    if isinstance(shape, DrakeCapsule):
        a, b = _segment(X_BG, shape.length())
        return Capsule(a=a, b=b, radius=shape.radius())
    if isinstance(shape, DrakeConvex):
        return _polygon_mesh_to_shape(shape.GetConvexHull(), X_BG)
    if isinstance(shape, DrakeMesh):
        path = shape.source().path() if shape.source().is_path() else None
        if path is not None and str(path).lower().endswith(".obj"):
            return _triangle_mesh_to_shape(ReadObjToTriangleSurfaceMesh(str(path), scale=shape.scale()), X_BG)
        return _polygon_mesh_to_shape(shape.GetConvexHull(), X_BG)
    raise ConfigError(f"{name}: {type(shape).__name__} has no finite volume the liquid can use; allowed: Sphere, Box, Cylinder, Capsule, Ellipsoid, Convex, Mesh")


def _marked(inspector: SceneGraphInspector, geometry) -> bool | None:
    """The geometry's (hydrowalk, volume) property in any of its roles, None if unset."""
    for properties in (
        inspector.GetProximityProperties(geometry),
        inspector.GetIllustrationProperties(geometry),
        inspector.GetPerceptionProperties(geometry),
    ):
        if properties is not None and properties.HasProperty(VOLUME_GROUP, VOLUME_PROPERTY):
            return bool(properties.GetProperty(VOLUME_GROUP, VOLUME_PROPERTY))
    return None


def body_shapes(plant: MultibodyPlant, inspector: SceneGraphInspector, body: RigidBody, role: str = "proximity") -> list[Shape]:
    """The liquid's shapes of one body from its geometries of ``role`` (body frame)."""
    if role not in ROLES:
        raise ConfigError(f"geometry role {role!r}; allowed: {', '.join(ROLES)}")
    frame = plant.GetBodyFrameIdIfExists(body.index())
    if frame is None:
        return []
    shapes = []
    if role == "marked":
        geometries = [g for g in inspector.GetGeometries(frame) if _marked(inspector, g) is True]
    else:
        geometries = [g for g in inspector.GetGeometries(frame, ROLES[role]) if _marked(inspector, g) is not False]
    for geometry in geometries:
        name = inspector.GetName(geometry)
        shapes.append(shape_from_geometry(inspector.GetShape(geometry), inspector.GetPoseInFrame(geometry), name))
    return shapes


def select_bodies(
    plant: MultibodyPlant, model_instances: Iterable[str | ModelInstanceIndex] = (), bodies: Iterable[str] = ()
) -> list[RigidBody]:
    """Bodies named in ``bodies`` (``name`` or ``instance::name``) within ``model_instances``
    (all instances when empty); every body of those instances when ``bodies`` is empty.
    The world body is never included."""
    instances = []
    for item in model_instances:
        if isinstance(item, str):
            if not plant.HasModelInstanceNamed(item):
                names = [plant.GetModelInstanceName(ModelInstanceIndex(i)) for i in range(plant.num_model_instances())]
                raise ConfigError(f"model instance {item!r} is not in the plant; instances: {', '.join(names)}")
            item = plant.GetModelInstanceByName(item)
        instances.append(item)
    candidates = []
    for i in range(plant.num_model_instances()):
        instance = ModelInstanceIndex(i)
        if instances and instance not in instances:
            continue
        candidates += [plant.get_body(index) for index in plant.GetBodyIndices(instance) if index != plant.world_body().index()]
    wanted = list(bodies)
    if not wanted:
        return candidates
    chosen = []
    for name in wanted:
        instance_name, _, body_name = name.rpartition("::")
        matches = [b for b in candidates if b.name() == body_name and (not instance_name or plant.GetModelInstanceName(b.model_instance()) == instance_name)]
        if len(matches) != 1:
            available = ", ".join(f"{plant.GetModelInstanceName(b.model_instance())}::{b.name()}" for b in candidates)
            what = "no body" if not matches else "more than one body"
            raise ConfigError(f"body {name!r}: {what} of that name; bodies: {available}")
        chosen.append(matches[0])
    return chosen


def plant_volumes(
    plant: MultibodyPlant,
    scene_graph: SceneGraph | SceneGraphInspector,
    model_instances: Iterable[str | ModelInstanceIndex] = (),
    bodies: Iterable[str] = (),
    role: str = "proximity",
    shapes: Mapping[str, Sequence[Shape]] | None = None,
) -> dict[RigidBody, list[Shape]]:
    """Volume shapes per chosen body: ``shapes[name]`` where given (the user's own), else the
    body's SceneGraph geometry of ``role``. Bodies with no volume are left out when chosen
    by instance, an error when named."""
    inspector = scene_graph.model_inspector() if isinstance(scene_graph, SceneGraph) else scene_graph
    named = list(bodies)
    volumes: dict[RigidBody, list[Shape]] = {}
    for body in select_bodies(plant, model_instances, named):
        own = None
        if shapes:
            own = shapes.get(body.name(), shapes.get(f"{plant.GetModelInstanceName(body.model_instance())}::{body.name()}"))
        found = list(own) if own is not None else body_shapes(plant, inspector, body, role)
        if found:
            volumes[body] = found
        elif named:
            raise ConfigError(f"body {body.name()!r} has no {role} geometry; give its shapes or choose another role")
    if not volumes:
        raise ConfigError(f"no chosen body has {role} geometry; bodies chosen: {', '.join(b.name() for b in select_bodies(plant, model_instances, named)) or 'none'}")
    return volumes
