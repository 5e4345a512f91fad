# paper.yaml with the shallow twist bound only in a liquid whose density x viscosity factor is above
# water's 1000; the field shallow_drag_baseline is that of commit 1a09fb8
# docs/ROBUSTNESS.md#a-shallow-sideways-walk-the-swing-thigh-twists-and-overshoots
name: paper_shallow_twist_thick_liquid
base: paper
blocks:
  pd: !PdTracking {shallow_drag_baseline: 1000.0}
