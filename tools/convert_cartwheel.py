"""Convert Cartwheel-3d's Bip character into hydrowalk's character file.

    python tools/convert_cartwheel.py third_party/cartwheel-3d/bip_character.yaml \
        hydrowalk/model/bip.yaml

Masses, inertias, joint placements, joint axes and limits come from the Cartwheel
file (Apache-2.0, Coros et al.). The volume shapes (for buoyancy, drag and the
visuals) and the foot contact spheres are hydrowalk's own design, listed below.

Cartwheel is y up, z forward, x left; Drake here is z up, x forward, y left. The
map (x, y, z)_cw -> (z, x, y)_drake is a proper rotation, so angle signs carry
over; it is applied here and nowhere else.
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml

NAMES = {
    "pelvis": "pelvis", "torso": "torso", "head": "head",
    "lUpperArm": "l_upper_arm", "lLowerArm": "l_lower_arm", "rUpperArm": "r_upper_arm", "rLowerArm": "r_lower_arm",
    "lUpperLeg": "l_upper_leg", "lLowerLeg": "l_lower_leg", "rUpperLeg": "r_upper_leg", "rLowerLeg": "r_lower_leg",
    "lFoot": "l_foot", "rFoot": "r_foot", "lToes": "l_toes", "rToes": "r_toes",
    "pelvis_torso": "pelvis_torso", "torso_head": "torso_head", "lShoulder": "l_shoulder", "rShoulder": "r_shoulder",
    "lElbow": "l_elbow", "rElbow": "r_elbow", "lHip": "l_hip", "rHip": "r_hip", "lKnee": "l_knee", "rKnee": "r_knee",
    "lAnkle": "l_ankle", "rAnkle": "r_ankle", "lToeJoint": "l_toe", "rToeJoint": "r_toe",
}


def to_drake(v: list[float]) -> list[float]:
    x, y, z = (float(c) for c in v)
    return [round(z, 6) + 0.0, round(x, 6) + 0.0, round(y, 6) + 0.0]


SKIN = [0.86, 0.72, 0.60, 1.0]
SHIRT = [0.20, 0.40, 0.75, 1.0]
TROUSERS = [0.25, 0.25, 0.32, 1.0]
SHOES = [0.15, 0.12, 0.10, 1.0]


def sym(side: str, y: float) -> float:
    return y if side == "l" else -y


def volume_shapes() -> dict[str, dict]:
    """hydrowalk's per-body volumes and colours, body frame (COM origin), Drake axes.

    Sized so each body's density lies in 950..1100 kg/m^3 (the torso lighter for the
    lungs) and neighbouring shapes barely overlap at the joints.
    """
    shapes: dict[str, dict] = {
        "pelvis": {"volume": [{"Ellipsoid": {"center": [-0.01, 0.0, 0.045], "radii": [0.12, 0.175, 0.14]}}], "color": TROUSERS},
        "torso": {"volume": [{"Ellipsoid": {"center": [0.0, 0.0, -0.005], "radii": [0.135, 0.195, 0.21]}}], "color": SHIRT},
        "head": {"volume": [{"Sphere": {"center": [0.0, 0.0, 0.02], "radius": 0.105}}], "color": SKIN},
    }
    for s in "lr":
        shapes[f"{s}_upper_arm"] = {"volume": [{"Capsule": {"a": [0.0, sym(s, -0.125), 0.0], "b": [0.0, sym(s, 0.135), 0.0], "radius": 0.046}}], "color": SHIRT}
        shapes[f"{s}_lower_arm"] = {"volume": [{"Capsule": {"a": [0.0, sym(s, -0.18), 0.0], "b": [0.0, sym(s, 0.2), 0.0], "radius": 0.035}}], "color": SKIN}
        shapes[f"{s}_upper_leg"] = {"volume": [{"Capsule": {"a": [0.0, 0.0, 0.12], "b": [0.0, 0.0, -0.2], "radius": 0.069}}], "color": TROUSERS}
        shapes[f"{s}_lower_leg"] = {"volume": [{"Capsule": {"a": [0.0, 0.0, 0.15], "b": [0.005, 0.0, -0.2], "radius": 0.048}}], "color": TROUSERS}
        shapes[f"{s}_foot"] = {"volume": [{"Box": {"center": [-0.015, 0.0, 0.001], "size": [0.16, 0.088, 0.068]}}], "color": SHOES}
        shapes[f"{s}_toes"] = {"volume": [{"Box": {"center": [0.0175, 0.0, 0.007], "size": [0.055, 0.088, 0.04]}}], "color": SHOES}
    return shapes


FOOT_SPHERE_RADIUS = 0.01
FOOT_SOLE_Z = -0.033  # sole of Cartwheel's foot box, foot frame [m]
TOES_SOLE_Z = -0.013  # the same sole plane in the toes frame [m]


def contact_shapes(body: str) -> list[dict]:
    """Foot and toe contact spheres; every other body collides with its volume."""
    r = FOOT_SPHERE_RADIUS
    if body.endswith("_foot"):
        # Four corners, 7 cm apart laterally: wider than Cartwheel's 5 cm box for grip against yaw.
        return [{"Sphere": {"center": [x, y, FOOT_SOLE_Z + r], "radius": r}} for x in (-0.08, 0.05) for y in (-0.035, 0.035)]
    if body.endswith("_toes"):
        return [{"Sphere": {"center": [0.03, y, TOES_SOLE_Z + r], "radius": r}} for y in (-0.03, 0.03)]
    return []


# Ball joint frames: the joint frame's y axis (the pitch of BallRpyJoint, singular at
# +-pi/2) is put on an axis that neither walking nor a fall turns by pi/2.
#  - hips: J = (y, -x, z): roll = flexion, pitch = adduction, yaw = twist about the vertical
#    (a stance foot spinning on the floor twists the hip by more than 1.4 rad; the leg
#    cannot be spread sideways that far).
#  - back, neck: J = (y, z, x): roll = flexion, pitch = twist, yaw = abduction.
#  - shoulders: J = (x, -z, y): the arm hangs by a rotation of ~pi/2 about x (roll);
#    arm swing about y is yaw; pitch is the twist about the vertical, never near pi/2.
PITCH_LIMIT = 1.2  # [rad], 0.37 rad short of the singularity

BALL_FRAMES = {
    "hip": [[0, 1, 0], [-1, 0, 0], [0, 0, 1]],
    "spine": [[0, 1, 0], [0, 0, 1], [1, 0, 0]],
    "shoulder": [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
}


def convert(cw: dict) -> dict:
    bodies_cw = [cw["root"], *cw["arbs"]]
    designed = volume_shapes()
    bodies = []
    for b in bodies_cw:
        name = NAMES[b["name"]]
        moi = b["moi"]
        bodies.append({
            "name": name,
            "mass": float(b["mass"]),
            "inertia": [float(moi[2]), float(moi[0]), float(moi[1])],
            "volume": designed[name]["volume"],
            "contact": contact_shapes(name),
            "color": designed[name]["color"],
        })
    joints = []
    for j in cw["joints"]:
        name = NAMES[j["name"]]
        out = {
            "name": name,
            "parent": NAMES[j["parent"]],
            "child": NAMES[j["child"]],
            "position_in_parent": to_drake(j["posInParent"]),
            "position_in_child": to_drake(j["posInChild"]),
        }
        lim = [float(v) for v in j["limits"]]
        base = name[2:] if name[:2] in ("l_", "r_") else name
        big = base in ("hip", "knee")
        out["effort_limit"] = 200.0 if big else 100.0
        if j["type"] == "HingeJoint":
            out["type"] = "revolute"
            out["axis"] = to_drake(j["axis"])
            out["lower"], out["upper"] = [lim[0]], [lim[1]]
        elif j["type"] == "UniversalJoint":
            out["type"] = "universal"
            out["axes"] = [to_drake(j["parentAxis"]), to_drake(j["childAxis"])]
            out["lower"], out["upper"] = [lim[0], lim[2]], [lim[1], lim[3]]
        elif j["type"] == "BallInSocketJoint":
            out["type"] = "ball"
            frame = BALL_FRAMES["shoulder" if base == "shoulder" else "hip" if base == "hip" else "spine"]
            out["frame_axes"] = frame
            # Cartwheel limits are (swing1, swing2, twist); map each to the joint-frame
            # coordinate whose axis matches (up to sign) the Drake direction of that axis.
            swing1 = to_drake(j["swingAxis1"])
            twist = to_drake(j["twistAxis"])
            swing2 = [abs(a) for a in _cross(twist, swing1)]
            ranges = {tuple(abs(a) for a in swing1): (lim[0], lim[1]), tuple(swing2): (lim[2], lim[3]), tuple(abs(a) for a in twist): (lim[4], lim[5])}
            lower, upper = [], []
            for axis in frame:
                key = tuple(float(abs(a)) for a in axis)
                lo, hi = ranges[key]
                sign = 1.0 if sum(axis) > 0 else -1.0
                lo, hi = (lo, hi) if sign > 0 else (-hi, -lo)
                lower.append(lo)
                upper.append(hi)
            # BallRpyJoint is singular at |pitch| = pi/2: targets are clamped to these
            # limits, so the pitch range is kept within +-PITCH_LIMIT.
            lower[1], upper[1] = max(lower[1], -PITCH_LIMIT), min(upper[1], PITCH_LIMIT)
            out["lower"], out["upper"] = lower, upper
        else:
            raise ValueError(f"unsupported joint type {j['type']}")
        joints.append(out)
    return {
        "name": "bip",
        "source": "Cartwheel-3d bip_character.yaml (Coros, Beaudoin, van de Panne; Apache-2.0), converted by tools/convert_cartwheel.py",
        "root": NAMES[cw["root"]["name"]],
        "friction": 0.8,
        "feet": ["l_foot", "r_foot", "l_toes", "r_toes"],
        "bodies": bodies,
        "joints": joints,
    }


def _cross(a: list[float], b: list[float]) -> list[float]:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


class _TaggedDumper(yaml.SafeDumper):
    pass


def _dump(data: dict) -> str:
    def shape(d: dict) -> str:
        (tag, fields), = d.items()
        inner = ", ".join(f"{k}: {v}" for k, v in fields.items())
        return f"!{tag} {{{inner}}}"

    lines = [
        "# The Bip humanoid (28 joint DOF + floating base, 70.4 kg) in Drake axes: z up, x forward, y left.",
        "# Generated by tools/convert_cartwheel.py from Cartwheel-3d's bip_character.yaml (Apache-2.0).",
        "# Field meanings: hydrowalk/model/character.py. Do not edit by hand: edit the converter.",
        f"name: {data['name']}",
        f"source: \"{data['source']}\"",
        f"root: {data['root']}",
        f"friction: {data['friction']}",
        f"feet: {data['feet']}",
        "bodies:",
    ]
    for b in data["bodies"]:
        lines.append(f"- name: {b['name']}")
        lines.append(f"  mass: {b['mass']}")
        lines.append(f"  inertia: {b['inertia']}")
        lines.append("  volume: [" + ", ".join(shape(s) for s in b["volume"]) + "]")
        lines.append("  contact: [" + ", ".join(shape(s) for s in b["contact"]) + "]")
        lines.append(f"  color: {b['color']}")
    lines.append("joints:")
    for j in data["joints"]:
        lines.append(f"- name: {j['name']}")
        for k in ("type", "parent", "child", "position_in_parent", "position_in_child", "axis", "axes", "frame_axes", "lower", "upper", "effort_limit"):
            if k in j:
                lines.append(f"  {k}: {j[k]}")
    return "\n".join(lines) + "\n"


def main(argv: list[str]) -> int:
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    cw = yaml.safe_load(Path(argv[1]).read_text())
    Path(argv[2]).write_text(_dump(convert(cw)))
    print(f"wrote {argv[2]}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
