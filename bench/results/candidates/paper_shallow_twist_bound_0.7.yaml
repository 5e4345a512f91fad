# paper.yaml with the swing hip's shallow twist excess bound at 0.7 rad instead of 0.5
# docs/ROBUSTNESS.md#a-shallow-sideways-walk-the-swing-thigh-twists-and-overshoots
name: paper_shallow_twist_bound_0.7
base: paper
blocks:
  pd: !PdTracking {shallow_swing_twist_excess_bound: 0.7, shallow_weight_share: 0.85}
