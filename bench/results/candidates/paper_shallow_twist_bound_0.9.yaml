# paper.yaml with the swing hip's shallow twist excess bound at 0.9 rad: above the lift-off twist of a
# slow walk that holds its line in 0.5 m of water (up to 0.81 rad), below the runaway twist of the
# sideways walks that fall without a shallow bound (1.41-1.60 rad)
# docs/ROBUSTNESS.md#a-shallow-sideways-walk-the-swing-thigh-twists-and-overshoots
name: paper_shallow_twist_bound_0.9
base: paper
blocks:
  pd: !PdTracking {shallow_swing_twist_excess_bound: 0.9, shallow_weight_share: 0.85}
