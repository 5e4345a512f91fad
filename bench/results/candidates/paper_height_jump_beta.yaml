# paper.yaml with the foot placement's offset learning at beta 0.1 for 8 step ends after the liquid
# height under the pelvis jumps, so the gaits the combiner switches to get the offset they need
# (docs/ROBUSTNESS.md#a-water-height-step-the-gait-switches-at-the-next-strike-the-foot-placement-lags)
# Not in the product: it needs bench/results/candidates/height_jump_beta_variant.patch (on 667a416).
name: paper_height_jump_beta
base: paper
blocks:
  foot_placement: !ImmersedIpm {alpha: 0.15, beta: 0.03, offset_hold_steps: 2, height_jump_steps: 8, height_jump_beta: 0.1}
