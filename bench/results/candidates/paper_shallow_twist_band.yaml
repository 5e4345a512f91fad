# runs on commit 519a1c0, whose !PdTracking has the fields shallow_band and shallow_band_bound
# paper.yaml with the swing hip's shallow twist bound continuous in the weight share w: 0.8 rad at
# w = 0.85, linear to 0.5 rad at w = 0.95 and above (about 0.2 m of water), 1.57 rad below w = 0.85
# docs/ROBUSTNESS.md#a-shallow-sideways-walk-the-swing-thigh-twists-and-overshoots
name: paper_shallow_twist_band
base: paper
blocks:
  pd: !PdTracking {shallow_swing_twist_excess_bound: 0.5, shallow_weight_share: 0.85, shallow_band: 0.1, shallow_band_bound: 0.8}
