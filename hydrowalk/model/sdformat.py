"""A character as an SDFormat model: written from a ``CharacterSpec``, read back with Drake's Parser.

``character_sdf(spec)`` writes a standard SDFormat 1.9 model (links with mass and
central inertia, ball / universal / revolute joints with their limits, collision and
visual geometry, colours) that Drake and any other SDFormat tool load. Drake's
SDFormat parser maps ``ball`` to ``BallRpyJoint`` and ``universal`` to
``UniversalJoint`` (axis = the joint frame's x, axis2 its y), so every joint of the
Bip is expressible without extensions.

Numbers that standard SDFormat cannot carry exactly ride along in attributes of the
``hydrowalk`` XML namespace, which SDFormat tools ignore:

- ``hydrowalk:shape`` on every visual and collision: the exact primitive (a capsule's
  end points, not only its pose and length), so the liquid sees the numbers of the
  character file;
- ``hydrowalk:axes`` on ball and universal joints (the joint frame's axes as unit
  vectors), ``hydrowalk:position_in_child``, and ``hydrowalk:lower`` /
  ``hydrowalk:upper`` / ``hydrowalk:effort_limit`` for every joint (SDFormat has no
  limits on a ball joint, and Drake creates an actuator for a hinge with a non-zero
  ``<effort>``, whereas hydrowalk applies torques as generalized forces limited by the
  controller, so every ``<effort>`` is 0).

``add_sdf_character`` parses the file with Drake's Parser and checks what Drake built
against those attributes. Drake resolves the poses through libsdformat's quaternion
pose graph (joint frame entries 2.2e-16 where the file means 0, positions a few 1e-17
off); ``add_character`` builds the same plant bit for bit by replaying that arithmetic
(``hydrowalk.model.sdformat_poses``), and the poses written here are the numbers it
replays.
"""

import dataclasses
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_load_typed
from pydrake.geometry import SceneGraph
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Joint

from hydrowalk.errors import ConfigError
from hydrowalk.geometry import Box, Capsule, Cylinder, Ellipsoid, Shape, Sphere
from hydrowalk.model.character import BodySpec, CharacterSpec, JointSpec
from hydrowalk.model.plant import CharacterModel
from hydrowalk.model.sdformat_poses import (
    UNIVERSAL_AXES,
    frame_rotation,
    joint_pose_numbers,
    link_pose_numbers,
    shape_pose,
    shape_pose_numbers,
    written,
)

NAMESPACE = "https://hydrowalk.dev/sdformat"
"""XML namespace of hydrowalk's attributes in an SDFormat file."""
DRAKE_NAMESPACE = "http://drake.mit.edu"
BIP_SDF_PATH = Path(__file__).with_name("bip.sdf")
DRAKE_JOINT_TYPES = {"revolute": "revolute", "universal": "universal", "ball": "ball_rpy"}
"""hydrowalk joint type -> Drake ``Joint.type_name()`` of what Drake's SDFormat parser builds."""
_HW = "{" + NAMESPACE + "}"
_SHAPE_TAGS = {Sphere: "Sphere", Capsule: "Capsule", Cylinder: "Cylinder", Box: "Box", Ellipsoid: "Ellipsoid"}


def _num(value: float) -> str:
    """Shortest text that reads back as the same double (0.0 and -0.0 as 0)."""
    (value,) = written([value])
    return "0" if value == 0.0 else repr(value)


def _nums(values) -> str:
    return " ".join(_num(v) for v in written(values))


def _shape_text(shape: Shape) -> str:
    """A one-line YAML flow node, e.g. ``!Capsule {a: [0, 0, 0.1], b: [0, 0, -0.2], radius: 0.05}``."""
    fields = []
    for name, value in vars(shape).items():
        text = "[" + ", ".join(_num(v) for v in value) + "]" if isinstance(value, list) else _num(value)
        fields.append(f"{name}: {text}")
    return f"!{_SHAPE_TAGS[type(shape)]} {{{', '.join(fields)}}}"


def _geometry_xml(shape: Shape) -> str:
    _, drake_shape = shape_pose(shape)
    if isinstance(shape, Sphere):
        return f"<sphere><radius>{_num(shape.radius)}</radius></sphere>"
    if isinstance(shape, Capsule):
        return f"<capsule><radius>{_num(shape.radius)}</radius><length>{_num(drake_shape.length())}</length></capsule>"
    if isinstance(shape, Cylinder):
        return f"<cylinder><radius>{_num(shape.radius)}</radius><length>{_num(drake_shape.length())}</length></cylinder>"
    if isinstance(shape, Box):
        return f"<box><size>{_nums(shape.size)}</size></box>"
    return f"<ellipsoid><radii>{_nums(shape.radii)}</radii></ellipsoid>"


def character_sdf(spec: CharacterSpec, comment: str = "") -> str:
    """The SDFormat text of ``spec`` (deterministic: same spec, same bytes)."""
    link_poses = link_pose_numbers(spec)
    out = ['<?xml version="1.0"?>']
    if comment:
        out.append(f"<!-- {comment} -->")
    out.append(f'<sdf version="1.9" xmlns:drake="{DRAKE_NAMESPACE}" xmlns:hydrowalk="{NAMESPACE}">')
    feet = " ".join(spec.feet)
    out.append(
        f'<model name="{spec.name}" hydrowalk:root="{spec.root}" hydrowalk:feet="{feet}" hydrowalk:friction="{_num(spec.friction)}">'
    )
    mu = _num(spec.friction)
    for body in spec.bodies:
        ixx, iyy, izz = body.inertia
        contact = "contact" if body.contact else "volume"
        out.append(f'  <link name="{body.name}" hydrowalk:collision_from="{contact}">')
        out.append(f"    <pose>{_nums(link_poses[body.name])}</pose>")
        out.append(
            f"    <inertial><mass>{_num(body.mass)}</mass><inertia><ixx>{_num(ixx)}</ixx><ixy>0</ixy><ixz>0</ixz>"
            f"<iyy>{_num(iyy)}</iyy><iyz>0</iyz><izz>{_num(izz)}</izz></inertia></inertial>"
        )
        for k, shape in enumerate(body.contact or body.volume):
            out.append(f'    <collision name="{body.name}_collision_{k}" hydrowalk:shape="{_shape_text(shape)}">')
            out.append(f"      <pose>{_nums(shape_pose_numbers(shape))}</pose><geometry>{_geometry_xml(shape)}</geometry>")
            out.append(
                f"      <drake:proximity_properties><drake:mu_static>{mu}</drake:mu_static>"
                f"<drake:mu_dynamic>{mu}</drake:mu_dynamic></drake:proximity_properties>"
            )
            out.append("    </collision>")
        for k, shape in enumerate(body.volume):
            out.append(f'    <visual name="{body.name}_visual_{k}" hydrowalk:shape="{_shape_text(shape)}">')
            out.append(f"      <pose>{_nums(shape_pose_numbers(shape))}</pose><geometry>{_geometry_xml(shape)}</geometry>")
            out.append(f"      <material><diffuse>{_nums(body.color)}</diffuse></material>")
            out.append("    </visual>")
        out.append("  </link>")
    for joint in spec.joints:
        attributes = [
            f'name="{joint.name}"',
            f'type="{joint.type}"',
            f'hydrowalk:position_in_child="{_nums(joint.position_in_child)}"',
            f'hydrowalk:lower="{_nums(joint.lower)}"',
            f'hydrowalk:upper="{_nums(joint.upper)}"',
            f'hydrowalk:effort_limit="{_num(joint.effort_limit)}"',
        ]
        if joint.type == "universal":
            attributes.append(f'hydrowalk:axes="{_nums(joint.axes)}"')
        elif joint.type == "ball":
            attributes.append(f'hydrowalk:axes="{_nums(joint.frame_axes)}"')
        out.append(f"  <joint {' '.join(attributes)}>")
        out.append(f"    <parent>{joint.parent}</parent><child>{joint.child}</child>")
        out.append(f'    <pose relative_to="{joint.parent}">{_nums(joint_pose_numbers(joint))}</pose>')
        if joint.type == "revolute":
            out.append(
                f"    <axis><xyz>{_nums(joint.axis)}</xyz><limit><lower>{_num(joint.lower[0])}</lower>"
                f"<upper>{_num(joint.upper[0])}</upper><effort>0</effort></limit></axis>"
            )
        elif joint.type == "universal":
            for tag, k in (("axis", 0), ("axis2", 1)):
                out.append(
                    f"    <{tag}><xyz>{' '.join(f'{v:g}' for v in UNIVERSAL_AXES[k])}</xyz><limit><lower>{_num(joint.lower[k])}</lower>"
                    f"<upper>{_num(joint.upper[k])}</upper><effort>0</effort></limit></{tag}>"
                )
        out.append("  </joint>")
    out.append("</model>")
    out.append("</sdf>")
    return "\n".join(out) + "\n"


# ----- reading ------------------------------------------------------------------------


def _floats(text: str | None) -> list[float]:
    return [float(v) for v in (text or "").split()]


def _shape(text: str, where: str) -> Shape:
    # yaml_load_typed reads a tagged union only as a field: wrap the node in a one-field document.
    try:
        return yaml_load_typed(schema=_ShapeHolder, data=f"shape: {text}").shape
    except RuntimeError as error:
        raise ConfigError(f"{where}: hydrowalk:shape: {text!r} is not a shape ({error})") from None


@dataclasses.dataclass
class _ShapeHolder:
    shape: Shape = dataclasses.field(default_factory=Sphere)


def read_character_sdf(path: Path | str = BIP_SDF_PATH) -> CharacterSpec:
    """The ``CharacterSpec`` written in a file made by ``character_sdf`` (exact numbers)."""
    path = Path(path)
    root = ET.parse(path).getroot()
    model = root.find("model")
    if model is None:
        raise ConfigError(f"{path}: no <model> element")
    spec = CharacterSpec(
        name=model.get("name", ""),
        root=model.get(_HW + "root", ""),
        feet=(model.get(_HW + "feet") or "").split(),
        friction=float(model.get(_HW + "friction", "0.8")),
        source=str(path.name),
    )
    for link in model.findall("link"):
        name = link.get("name", "")
        where = f"{path}: link {name!r}"
        inertia = link.find("inertial/inertia")
        mass = link.find("inertial/mass")
        if inertia is None or mass is None:
            raise ConfigError(f"{where}: needs <inertial> with <mass> and <inertia>")
        volume = [_shape(v.get(_HW + "shape", ""), where) for v in link.findall("visual")]
        collisions = [_shape(c.get(_HW + "shape", ""), where) for c in link.findall("collision")]
        diffuse = link.find("visual/material/diffuse")
        body = BodySpec(
            name=name,
            mass=float(mass.text),
            inertia=[float(inertia.find(k).text) for k in ("ixx", "iyy", "izz")],
            volume=volume,
            contact=collisions if link.get(_HW + "collision_from") == "contact" else [],
            color=_floats(diffuse.text) if diffuse is not None else BodySpec().color,
        )
        spec.bodies.append(body)
    for element in model.findall("joint"):
        name = element.get("name", "")
        kind = element.get("type", "")
        where = f"{path}: joint {name!r}"
        if kind not in DRAKE_JOINT_TYPES:
            raise ConfigError(f"{where}: type {kind!r}; allowed: {', '.join(DRAKE_JOINT_TYPES)}")
        pose = element.find("pose")
        joint = JointSpec(
            name=name,
            type=kind,
            parent=element.findtext("parent", ""),
            child=element.findtext("child", ""),
            position_in_parent=_floats(pose.text)[:3] if pose is not None else [0.0, 0.0, 0.0],
            position_in_child=_floats(element.get(_HW + "position_in_child")),
            lower=_floats(element.get(_HW + "lower")),
            upper=_floats(element.get(_HW + "upper")),
            effort_limit=float(element.get(_HW + "effort_limit", "100")),
        )
        axes = np.asarray(_floats(element.get(_HW + "axes")), float).reshape(-1, 3).tolist()
        if kind == "revolute":
            joint.axis = _floats(element.findtext("axis/xyz"))
        elif kind == "universal":
            joint.axes = axes
        else:
            joint.frame_axes = axes
        spec.joints.append(joint)
    return spec


def add_sdf_character(
    plant: MultibodyPlant,
    path: Path | str = BIP_SDF_PATH,
    scene_graph: SceneGraph | None = None,
    name: str | None = None,
) -> CharacterModel:
    """Parse a character's SDFormat file into an unfinalized plant with Drake's Parser.

    Each joint Drake built is checked against the file's hydrowalk attributes (type,
    frame poses within 1e-12, hinge limits); a mismatch is a ConfigError naming the
    file and joint. ``scene_graph`` is accepted for symmetry with ``add_character``:
    geometry is registered when the plant has a SceneGraph.
    """
    path = Path(path)
    spec = read_character_sdf(path)
    instance = Parser(plant).AddModels(str(path))[0]
    if name and name != plant.GetModelInstanceName(instance):
        plant.RenameModelInstance(instance, name)
    bodies = {b.name: plant.GetBodyByName(b.name, instance) for b in spec.bodies}
    joints: dict[str, Joint] = {}
    frames: dict[str, RotationMatrix] = {}
    for j in spec.joints:
        joint = plant.GetJointByName(j.name, instance)
        where = f"{path}: joint {j.name!r}"
        if joint.type_name() != DRAKE_JOINT_TYPES[j.type]:
            raise ConfigError(f"{where}: Drake parsed a {joint.type_name()} joint, expected {DRAKE_JOINT_TYPES[j.type]}")
        R = frame_rotation(j)
        expected = (
            (joint.frame_on_parent(), RigidTransform(R, np.asarray(j.position_in_parent, float))),
            (joint.frame_on_child(), RigidTransform(R, np.asarray(j.position_in_child, float))),
        )
        for frame, X in expected:
            error = np.max(np.abs(frame.GetFixedPoseInBodyFrame().GetAsMatrix34() - X.GetAsMatrix34()))
            if not error <= 1e-12:
                raise ConfigError(f"{where}: the pose Drake parsed differs from the hydrowalk attributes by {error:.3g}")
        if j.type == "revolute":
            parsed_limits = (joint.position_lower_limits()[0], joint.position_upper_limits()[0])
            if parsed_limits != (j.lower[0], j.upper[0]):
                raise ConfigError(f"{where}: <limit> {parsed_limits} differs from hydrowalk:lower/upper {j.lower}, {j.upper}")
        joints[j.name] = joint
        frames[j.name] = joint.frame_on_parent().GetFixedPoseInBodyFrame().rotation()
    for b in spec.bodies:
        if bodies[b.name].default_mass() != b.mass:
            raise ConfigError(f"{path}: link {b.name!r}: <mass> {bodies[b.name].default_mass()} differs from the file's {b.mass}")
    collision_ids = {}
    if plant.geometry_source_is_registered():
        collision_ids = {b.name: list(plant.GetCollisionGeometriesForBody(bodies[b.name])) for b in spec.bodies}
    return CharacterModel(spec, instance, bodies, joints, frames, collision_ids)
