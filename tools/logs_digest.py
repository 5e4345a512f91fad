"""A digest of a walk's telemetry, to check that a change left every logged value as it was.

    .venv/bin/python tools/logs_digest.py --json out/digest.json
    .venv/bin/python tools/logs_digest.py --code /tmp/old_checkout --label COMMIT --json out/old.json

Runs ``paper.yaml`` (or ``--diagram``) for ``--duration`` seconds (default 4) dry and in 0.5 and
1.0 m of water and writes, per walk, the SHA-256 of every telemetry channel (``run_scenario``'s
logs: the name and the bytes of each array, in name order) and of all of them together. Two
versions' digests are equal when every channel, every 10 ms, is equal to the last bit; the
metrics compare only what they summarise. ``--code`` imports hydrowalk from another checkout (an
archive: ``git archive COMMIT | tar -x -C DIR``).
"""

import argparse
import hashlib
import json
import sys
from pathlib import Path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--code", type=Path, default=Path(__file__).resolve().parents[1], help="checkout to import hydrowalk from")
    parser.add_argument("--label", help="the commit of --code when it is not a git checkout (e.g. an archive)")
    parser.add_argument("--diagram", default="paper")
    parser.add_argument("--duration", type=float, default=4.0)
    parser.add_argument("--json", type=Path, help="also write the result here")
    args = parser.parse_args()
    sys.path.insert(0, str(args.code.resolve()))

    import numpy as np

    from hydrowalk.bench.envelope import source_commit
    from hydrowalk.environment import Environment
    from hydrowalk.liquid.medium import Liquid
    from hydrowalk.runner import run_scenario
    from hydrowalk.scenario import load_scenario

    walks = []
    for height in (0.0, 0.5, 1.0):
        environment = Environment(name=f"water_{height}" if height > 0 else "dry", liquid=Liquid(height=height))
        result = run_scenario(load_scenario(args.diagram, [f"duration: {args.duration}"]), environment, progress=False)
        channels, total = {}, hashlib.sha256()
        for name in sorted(result.logs):
            data = np.ascontiguousarray(result.logs[name])
            channels[name] = hashlib.sha256(name.encode() + data.tobytes()).hexdigest()
            total.update(name.encode() + data.tobytes())
        walks.append({"environment": environment.name, "status": result.metrics["status"], "samples": len(result.logs.get("time", [])),
                      "digest": total.hexdigest(), "channels": channels})  # fmt: skip
        print(f"{environment.name:10s} {result.metrics['status']:6s} {len(channels)} channels  {total.hexdigest()}")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        out = {"commit": source_commit() or args.label, "diagram": args.diagram, "duration": args.duration, "walks": walks}
        args.json.write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
