# What `hydrowalk optimize` runs to optimize a reference gait for the controller paper.yaml ships:
# paper.yaml itself with the combiner replaced by !SingleReference, so the candidate drives the
# walk alone; every other block, the start and the targets follow paper.yaml.
#   hydrowalk optimize paper_optimize_shipped --start walk_v0.7_h1.00 --speed 0.7 --water-height 1.0 --out controllers/walk_v0.7_h1.00.yaml
base: paper
name: paper_optimize_shipped
description: paper.yaml's controller driven by one reference (the optimizer's candidate) instead of the blend of the grid.
blocks:
  combiner: !SingleReference {}
start: {approach_speed: null}  # a candidate is measured from a start at its own speed, without the walk-in
