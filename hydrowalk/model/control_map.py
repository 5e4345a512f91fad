"""What the controllers know about a character beyond its model file (``bip_control.yaml``).

The SDFormat file says what the character is (links, joints, geometry); this file
says what the walking controllers make of it: which joint plays which role while
the left leg is the stance leg, the left/right mirror map of joints and bodies, the
bodies allowed to touch the ground, and the soles (foot, toes, ankle, toe joint,
contact points and the ankle's height above a flat floor). ``character_control``
derives it from a ``CharacterSpec``; ``tools/bip_sdf.py`` writes it beside
``bip.sdf``, and a test checks both committed files are the tool's output.
"""

import dataclasses
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed

from hydrowalk.model.character import CharacterSpec

BIP_CONTROL_PATH = Path(__file__).with_name("bip_control.yaml")

ROLES_LEFT_STANCE = {
    "pelvis_torso": "pelvis_torso",
    "torso_head": "torso_head",
    "stance_hip": "l_hip",
    "swing_hip": "r_hip",
    "stance_knee": "l_knee",
    "swing_knee": "r_knee",
    "stance_ankle": "l_ankle",
    "swing_ankle": "r_ankle",
    "stance_shoulder": "l_shoulder",
    "swing_shoulder": "r_shoulder",
    "stance_elbow": "l_elbow",
    "swing_elbow": "r_elbow",
    "stance_toe": "l_toe",
    "swing_toe": "r_toe",
}
"""The Bip's roles (the Cartwheel-3d controller's naming, left leg in stance)."""


@dataclasses.dataclass
class Sole:
    foot: str = ""
    """Foot body."""
    toes: str = ""
    """Toes body (hinged to the foot)."""
    ankle: str = ""
    """Joint between the lower leg and the foot."""
    toe_joint: str = ""
    """Joint between the foot and the toes."""
    points: list[list[float]] = dataclasses.field(default_factory=list)
    """Contact sphere centres of foot and toes in the foot frame at zero toe angle, (x, y) [m]."""
    ankle_height: float = 0.0
    """Height of the ankle above the floor when the foot's contact spheres touch it [m]."""


@dataclasses.dataclass
class CharacterControl:
    model: str = ""
    """The character's SDFormat file, relative to this file."""
    roles_left_stance: dict[str, str] = dataclasses.field(default_factory=dict)
    """Joint each role drives while the left leg is the stance leg (the right stance mirrors it)."""
    mirror: dict[str, str] = dataclasses.field(default_factory=dict)
    """Left <-> right counterpart of every sided joint and body (both directions)."""
    feet: list[str] = dataclasses.field(default_factory=list)
    """Bodies allowed to touch the ground while walking."""
    soles: dict[str, Sole] = dataclasses.field(default_factory=dict)
    """The two soles, keys ``left`` and ``right``."""

    def role_joint(self, role: str, stance: int) -> str:
        """Joint name of ``role`` for stance 0 (left) or 1 (right)."""
        name = self.roles_left_stance[role]
        return self.mirror.get(name, name) if stance == 1 else name


def _sole(spec: CharacterSpec, side: str) -> Sole:
    foot, toes, ankle, toe = spec.body(f"{side}_foot"), spec.body(f"{side}_toes"), spec.joint(f"{side}_ankle"), spec.joint(f"{side}_toe")
    toes_in_foot = np.asarray(toe.position_in_parent) - np.asarray(toe.position_in_child)
    points = [list(map(float, np.asarray(c.center)[:2])) for c in foot.contact]
    points += [list(map(float, (toes_in_foot + np.asarray(c.center))[:2])) for c in toes.contact]
    lowest = min(s.center[2] - s.radius for s in foot.contact)
    return Sole(foot.name, toes.name, ankle.name, toe.name, points, float(ankle.position_in_child[2] - lowest))


def character_control(spec: CharacterSpec, model_file: str) -> CharacterControl:
    """The controller's map of a Bip-like character (sided names ``l_*`` / ``r_*``)."""
    mirror = {}
    for name in [b.name for b in spec.bodies] + [j.name for j in spec.joints]:
        for a, b in (("l_", "r_"), ("r_", "l_")):
            if name.startswith(a):
                mirror[name] = b + name[2:]
    return CharacterControl(
        model=model_file,
        roles_left_stance=dict(ROLES_LEFT_STANCE),
        mirror=mirror,
        feet=list(spec.feet),
        soles={"left": _sole(spec, "l"), "right": _sole(spec, "r")},
    )


def control_yaml(control: CharacterControl, comment: str = "") -> str:
    header = "".join(f"# {line}\n" for line in comment.splitlines())
    return header + yaml_dump_typed(control)


def load_character_control(path: Path | str = BIP_CONTROL_PATH) -> CharacterControl:
    return yaml_load_typed(schema=CharacterControl, filename=str(path))
