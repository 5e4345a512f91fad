# paper.yaml with the swing hip's twist excess bound at 0.5 rad where buoyancy leaves at least 85 % of
# the weight on the legs: paper.yaml's blocks as they are shipped, run on code whose paper.yaml was without it
# docs/ROBUSTNESS.md#a-shallow-sideways-walk-the-swing-thigh-twists-and-overshoots
name: paper_shallow_twist_bound_0.5
base: paper
blocks:
  pd: !PdTracking {shallow_swing_twist_excess_bound: 0.5, shallow_weight_share: 0.85}
