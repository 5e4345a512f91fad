# paper.yaml with the blend height moved by at most 5 mm per gait step, so a water height that jumps
# hands the walk to the new gaits over many steps and the foot placement's offset learns along
# (docs/ROBUSTNESS.md#a-water-height-step-the-gait-switches-at-the-next-strike-the-foot-placement-lags)
# Not in the product: it needs bench/results/candidates/blend_height_step_variant.patch (on 667a416).
name: paper_blend_height_step_0.005
base: paper
blocks:
  combiner: !ReferenceCombiner {drag_height_exponent: 1.0, blend_height_step: 0.005}
