#!/usr/bin/env bash
# Optimize the shallow grid gaits (issue 6) in resumable stages, one worker each.
# Usage: tools/shallow_stages.sh [GENERATIONS_PER_STAGE]   (default 6; rerun to continue)
# Each stage: score the start candidates, keep the better as the stage's fixed start
# (copied into its log folder so --resume reads the same bounds), optimize, commit the stage.
# The optimum goes to controllers/logs/NAME/optimized.yaml, not into the combiner's grid:
# in session 4 every optimum walked at its own speed but the combiner's blend of two of them
# at 0.6 m/s fell within 2-3 s (docs/OPTIMIZATION.md), so promoting one into the grid needs
# that check first.
set -u
cd "$(dirname "$0")/.."
GENS=${1:-6}
HW=.venv/bin/hydrowalk
stage() {  # name speed height candidate...
  local name=$1 speed=$2 height=$3; shift 3
  local logs=controllers/logs/$name
  mkdir -p "$logs"
  if [ ! -f "$logs/start.yaml" ]; then
    local best="" best_f=""
    for cand in "$@"; do
      local f
      f=$($HW optimize paper_optimize --start "$cand" --speed "$speed" --water-height "$height" --score \
          | python3 -c 'import json,sys; print(json.loads(sys.stdin.read().strip().splitlines()[-1])["fitness"])')
      echo "$name: start candidate $cand scores $f"
      echo "{\"candidate\": \"$cand\", \"fitness\": $f}" >> "$logs/start_candidates.jsonl"
      if [ -z "$best" ] || python3 -c "import sys; sys.exit(0 if $f < $best_f else 1)"; then best=$cand; best_f=$f; fi
    done
    cp "controllers/$best.yaml" "$logs/start.yaml" 2>/dev/null || cp "$best" "$logs/start.yaml"
    cp "controllers/$name.yaml" "$logs/hand_tuned.yaml"
    $HW optimize paper_optimize --start "$logs/hand_tuned.yaml" --speed "$speed" --water-height "$height" --score \
      | tail -1 > "$logs/hand_tuned_score.json"
  fi
  local resume=""
  [ -f "$logs/checkpoint.pkl" ] && resume=--resume
  $HW optimize paper_optimize --start "$logs/start.yaml" --speed "$speed" --water-height "$height" \
      --out "$logs/optimized.yaml" --work-dir "$logs" --workers 1 $resume --set "cma: {seed: 1, max_generations: 40, stop_after: $GENS}"
  for i in 1 2 3 4 5; do
    git add "$logs" && git commit -q -m "Optimize $name: stage to generation $GENS (tools/shallow_stages.sh)" -- "$logs" && break
    sleep 5
  done
}
stage walk_v0.7_h0.50 0.7 0.5 walk_v0.7_h0.50
stage walk_v0.3_h0.50 0.3 0.5 walk_v0.3_h0.50
O=controllers/logs
stage walk_v0.7_h0.25 0.7 0.25 walk_v0.7_h0.25 $O/walk_v0.7_h0.50/optimized.yaml
stage walk_v0.3_h0.25 0.3 0.25 walk_v0.3_h0.25 $O/walk_v0.3_h0.50/optimized.yaml
stage walk_v0.7_h0.00 0.7 0.0 walk_v0.7_h0.00 $O/walk_v0.7_h0.25/optimized.yaml
stage walk_v0.3_h0.00 0.3 0.0 walk_v0.3_h0.00 $O/walk_v0.3_h0.25/optimized.yaml
