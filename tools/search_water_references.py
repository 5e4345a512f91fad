"""Quick random search of water reference variants (issue 5 item 5; a later CMA-ES issue replaces it).

For one (speed, water height) it samples a handful of variant parameters (pelvis pitch,
torso lean, swing-foot lift and its horizontal timing), writes each candidate as a
variant of the standard controller, runs ``diagrams/paper.yaml``-style walks of
``--duration`` seconds and keeps the best (longest survival, then smallest speed error).

    .venv/bin/python tools/search_water_references.py --speed 0.6 --height 0.5 --n 20 --out out/search_0.5.json

Prints one JSON line per candidate; ``--write FILE`` writes the best as a variant file.
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

STANDARD = ROOT / "controllers" / "bip_walk_simbicon.yaml"


def variant_dict(p: dict, name: str, speed: float, height: float) -> dict:
    """A variant (only what differs from the standard) from search parameters ``p``."""
    std = yaml.safe_load(STANDARD.read_text())
    by_role = {t["joint"]: t for t in std["trajectories"]}
    root = json.loads(json.dumps(by_role["root"]))
    root["components"][0]["knots"] = [[k[0], p["root_pitch"]] for k in root["components"][0]["knots"]]
    torso = json.loads(json.dumps(by_role["pelvis_torso"]))
    torso["components"][1]["knots"] = [[k[0], k[1] + p["torso_pitch"]] for k in torso["components"][1]["knots"]]
    td, hp, s1, s2, s3 = p["touchdown"], p["lift"], p["s1"], p["s2"], p["s3"]
    swing = {
        "height": [[0.0, 0.0], [0.15, 0.6 * hp], [0.4, hp], [0.5 * (0.4 + td) + 0.05, 0.5 * hp], [td, 0.0], [1.0, -0.03]],
        "horizontal": [[0.0, 0.0], [0.1, s1], [0.3, s2], [0.5, s3], [0.7, 1.0], [1.0, 1.0]],
    }
    return {
        "name": name,
        "description": f"{speed} m/s in {height} m of liquid (tools/search_water_references.py)",
        "source": "hydrowalk tools/search_water_references.py on Cartwheel-3d's bip_walking_simbicon (Apache-2.0)",
        "speed": speed,
        "water_height": height,
        "trajectories": [root, torso],
        "swing_foot": swing,
    }


def sample(rng, lift=(0.05, 0.3)) -> dict:
    s1 = rng.uniform(0.0, 0.35)
    s2 = rng.uniform(max(s1, 0.5), 0.95)
    return {
        "root_pitch": rng.uniform(-0.08, 0.07),
        "torso_pitch": rng.uniform(-0.1, 0.1),
        "lift": rng.uniform(*lift),
        "touchdown": rng.uniform(0.75, 0.95),
        "s1": s1,
        "s2": s2,
        "s3": rng.uniform(max(s2, 0.8), 1.0),
    }


def evaluate(p: dict, speed: float, height: float, duration: float, diagram: str, seed: int, workdir: Path) -> dict:
    from hydrowalk.environment import load_environment
    from hydrowalk.runner import run_scenario
    from hydrowalk.scenario import load_scenario, resolve_resource

    std = yaml.safe_load(STANDARD.read_text())
    var = variant_dict(p, "candidate", speed, height)
    roles = {t["joint"]: t for t in var["trajectories"]}
    std["trajectories"] = [roles.get(t["joint"], t) for t in std["trajectories"]]
    std["swing_foot"] = var["swing_foot"]
    full = workdir / "candidate_full.yaml"
    full.write_text(yaml.safe_dump(std, sort_keys=False))
    overlays = [
        f"duration: {duration}",
        f"seed: {seed}",
        f"target: {{sagittal_speed: {speed}}}",
        f"controllers: [{full}]",
        "blocks: {combiner: !SingleReference {}}",
    ]
    sc = load_scenario(diagram, overlays)
    env_path = resolve_resource(sc.environment, "environments", relative_to=Path(sc.source))
    env = load_environment(env_path, f"liquid: {{height: {height}, profile: []}}") if height >= 0 else load_environment(env_path)
    m = run_scenario(sc, env, progress=False).metrics
    survived = m["sim_time"] if m["status"] != "ok" else duration
    err = m["sagittal_speed_error"] if m["sagittal_speed_error"] is not None else 1.0
    return {
        "params": p,
        "status": m["status"],
        "survived": survived,
        "speed_error": err,
        "score": survived - 5.0 * err,
        "rtf": m["real_time_factor"],
    }


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--speed", type=float, default=0.6)
    ap.add_argument("--height", type=float, default=0.5)
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--duration", type=float, default=8.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--diagram", default=str(ROOT / "diagrams" / "paper.yaml"))
    ap.add_argument("--start", default="", help="JSON parameters to evaluate first")
    ap.add_argument("--write", default="", help="write the best candidate as a variant file")
    ap.add_argument("--name", default="")
    ap.add_argument("--lift", type=float, nargs=2, default=[0.05, 0.3], help="range of the swing-foot lift [m]")
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    workdir = Path("/tmp") / f"hydrowalk_search_{args.speed}_{args.height}"
    workdir.mkdir(exist_ok=True)
    best = None
    candidates = [json.loads(args.start)] if args.start else []
    while len(candidates) < args.n:
        candidates.append(sample(rng, tuple(args.lift)))
    for p in candidates:
        r = evaluate(p, args.speed, args.height, args.duration, args.diagram, 0, workdir)
        print(json.dumps(r), flush=True)
        if best is None or r["score"] > best["score"]:
            best = r
    print("BEST", json.dumps(best), flush=True)
    if args.write and best is not None:
        Path(args.write).write_text(
            yaml.safe_dump(variant_dict(best["params"], args.name or Path(args.write).stem, args.speed, args.height), sort_keys=False)
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
