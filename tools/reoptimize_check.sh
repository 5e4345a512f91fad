#!/usr/bin/env bash
# The 60 s walk of paper.yaml at a re-optimized gait's speed and height (tools/reoptimize.py), once
# with the shipped grid and once with a copy of the grid, controllers/logs/reoptimize/grid_GAIT/
# (ignored by git), that holds the continuation's best candidate bench/results/reoptimize/GAIT.yaml
# in the shipped gait's place. Metrics go to bench/results/reoptimize/check/GAIT_{shipped,candidate}_seedS.json;
# a run whose metrics exist is skipped.
# Usage: tools/reoptimize_check.sh GAIT [SEED ...] (default seeds 0 1 2); PYTHON (default .venv/bin/python).
set -eu
cd "$(dirname "$0")/.."
PY=${PYTHON:-.venv/bin/python}
name=$1; shift
seeds=${*:-0 1 2}
v=${name#walk_v}; v=${v%%_h*}; h=${name##*_h}
grid=controllers/logs/reoptimize/grid_$name
mkdir -p "$grid" bench/results/reoptimize/check
cp controllers/walk_v*_h*.yaml "$grid/"
cp "bench/results/reoptimize/$name.yaml" "$grid/$name.yaml"
for seed in $seeds; do
  for which in shipped candidate; do
    metrics=bench/results/reoptimize/check/${name}_${which}_seed$seed.json
    [ -s "$metrics" ] && continue
    set_grid=()
    [ "$which" = candidate ] && set_grid=(--set "blocks: {combiner: !ReferenceCombiner {directory: $grid}}")
    echo "$(date -u +%T) $name $which seed $seed"
    $PY -m hydrowalk.cli run paper --speed "$v" --water-height "$h" --duration 60 --seed "$seed" \
        --metrics "$metrics" --quiet "${set_grid[@]}"
  done
done
