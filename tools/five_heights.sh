#!/usr/bin/env bash
# Time one speed's five-height continuation end to end (the wall time to optimize the five
# heights of one speed on a 2-core machine): 0 -> 0.25 -> 0.5 -> 0.75 -> 1.0 m, each stage
# started from the previous stage's optimum (the first from the grid's dry gait), all cores,
# seed 1, default weights, GENERATIONS per stage. Rerun to continue: a stage resumes from its
# checkpoint, and a finished stage only rereads its checkpoint (a few seconds, one line in
# stage_calls.jsonl). The wall times go to bench/results/five_heights_v<SPEED>.json. The optima stay
# in controllers/logs/five_v<SPEED>_h<H>/ (ignored by git; the grid is not changed: these stages
# run without the blend check, docs/OPTIMIZATION.md).
# Usage: tools/five_heights.sh [SPEED] [GENERATIONS_PER_STAGE] [WORKERS] [TAG] [SET]
#   (default 0.7 3 2 five ""): TAG names the stage folders (controllers/logs/<TAG>_v<SPEED>_h<H>) and
#   the timing file (bench/results/five_heights_<TAG>_v<SPEED>.json; "five" keeps five_heights_v<SPEED>.json);
#   SET is one more optimization-config overlay, e.g. "post_window_time: 0.5".
#   DIAGRAM (environment variable, default paper_optimize: the diagram bench/results/five_heights_v0.7.json
#   was measured in) picks the optimizer diagram, e.g. DIAGRAM=paper for the shipped controller.
set -eu
cd "$(dirname "$0")/.."
SPEED=${1:-0.7}
GENS=${2:-3}
WORKERS=${3:-2}
TAG=${4:-five}
SET=${5:-}
HW=.venv/bin/hydrowalk
DIAGRAM=${DIAGRAM:-paper_optimize}
OUT=bench/results/five_heights_v$SPEED.json
[ "$TAG" = five ] || OUT=bench/results/five_heights_${TAG}_v$SPEED.json
extra=()
[ -n "$SET" ] && extra=(--set "$SET")
start=controllers/walk_v${SPEED}_h0.00.yaml
for h in 0.00 0.25 0.50 0.75 1.00; do
  logs=controllers/logs/${TAG}_v${SPEED}_h$h
  mkdir -p "$logs"
  [ -f "$logs/start.yaml" ] || cp "$start" "$logs/start.yaml"
  resume=""
  [ -f "$logs/checkpoint.pkl" ] && resume=--resume
  t0=$(date +%s)
  $HW optimize "$DIAGRAM" --start "$logs/start.yaml" --speed "$SPEED" --water-height "$h" \
      --out "$logs/optimized.yaml" --work-dir "$logs" --workers "$WORKERS" $resume \
      --set "cma: {seed: 1, max_generations: 40, stop_after: $GENS}" "${extra[@]}"
  t1=$(date +%s)
  echo "{\"height\": $h, \"wall_s_this_call\": $((t1 - t0)), \"resumed\": \"$resume\", \"generations\": $GENS, \"workers\": $WORKERS}" >> "$logs/stage_calls.jsonl"
  start=$logs/optimized.yaml
done
.venv/bin/python - "$SPEED" "$OUT" "$TAG" <<'PY'
import json, sys
from pathlib import Path
speed, out, tag = sys.argv[1], Path(sys.argv[2]), sys.argv[3]
stages = []
for h in ("0.00", "0.25", "0.50", "0.75", "1.00"):
    logs = Path(f"controllers/logs/{tag}_v{speed}_h{h}")
    calls = [json.loads(line) for line in (logs / "stage_calls.jsonl").read_text().splitlines()]
    log = json.loads((logs / "log.json").read_text())
    result = json.loads((logs / "result.json").read_text()) if (logs / "result.json").exists() else {}
    stages.append({"height": float(h), "wall_s": sum(c["wall_s_this_call"] for c in calls), "calls": calls,
                   "generations": len(log) if isinstance(log, list) else None, "result": result})
out.write_text(json.dumps({"speed": float(speed), "stages": stages, "total_wall_s": sum(s["wall_s"] for s in stages)}, indent=1))
print(f"five heights at {speed} m/s: {sum(s['wall_s'] for s in stages) / 60:.1f} min wall")
PY
