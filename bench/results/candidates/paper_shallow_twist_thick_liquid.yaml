# paper.yaml with the shallow twist bound only in a liquid whose density x viscosity is above water's
# docs/ROBUSTNESS.md#a-shallow-bound-only-in-a-liquid-thicker-than-water
name: paper_shallow_twist_thick_liquid
base: paper
blocks:
  pd: !PdTracking {shallow_drag_baseline: 1000.0}
