#!/usr/bin/env bash
# Score each shipped gait on eq. (2) in diagrams/paper.yaml, then continue it there for one CMA-ES
# generation from itself (the shipped gait scored as a candidate too, cma.score_start), one gait
# after the other on one worker. The checks beside eq. (2) are the configs
# bench/results/reoptimize/continue_v<SPEED>.yaml (the 0.3 m/s gaits blended with the shipped
# 0.7 m/s gait of their height). Scores go to bench/results/reoptimize/scores/<gait>.json, the best
# candidate of each continuation to bench/results/reoptimize/<gait>.yaml, checkpoints and
# result.json to controllers/logs/reoptimize/<gait>/ (ignored by git). A gait whose score or
# result.json exists is skipped, so rerunning continues where a stopped run left off.
# Then: python tools/reoptimize_summary.py.
# Usage: tools/reoptimize.sh [score|continue|all] (default all); PYTHON (default .venv/bin/python).
set -eu
cd "$(dirname "$0")/.."
PY=${PYTHON:-.venv/bin/python}
WHAT=${1:-all}
CMA='cma: {seed: 1, sigma0: 0.02, stop_after: 1}'
GAITS=()
for v in 0.7 0.3; do for h in 1.00 0.75 0.50 0.25 0.00; do GAITS+=("$v $h"); done; done
mkdir -p bench/results/reoptimize/scores
args_of() {  # speed height -> the optimize arguments both steps share
  local v=$1 h=$2 partner=()
  [ "$v" = 0.3 ] && partner=(--set "blend: {partner: walk_v0.7_h$h}")
  ARGS=(paper --start "controllers/walk_v${v}_h$h.yaml" --speed "$v" --water-height "$h"
        --config "bench/results/reoptimize/continue_v$v.yaml" "${partner[@]}")
}
if [ "$WHAT" != continue ]; then
  for g in "${GAITS[@]}"; do
    set -- $g; name=walk_v$1_h$2; args_of "$1" "$2"
    score=bench/results/reoptimize/scores/$name.json
    [ -s "$score" ] && continue
    echo "$(date -u +%T) score $name"
    $PY -m hydrowalk.cli optimize "${ARGS[@]}" --workers 1 --score > "$score.tmp"
    mv "$score.tmp" "$score"
  done
fi
if [ "$WHAT" != score ]; then
  for g in "${GAITS[@]}"; do
    set -- $g; name=walk_v$1_h$2; args_of "$1" "$2"
    work=controllers/logs/reoptimize/$name
    [ -s "$work/result.json" ] && continue
    resume=()
    [ -f "$work/checkpoint.pkl" ] && resume=(--resume)
    echo "$(date -u +%T) continue $name"
    $PY -m hydrowalk.cli optimize "${ARGS[@]}" --out "bench/results/reoptimize/$name.yaml" \
        --work-dir "$work" --workers 1 --set "$CMA" "${resume[@]}"
  done
fi
echo "$(date -u +%T) done"
