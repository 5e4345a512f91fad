# paper.yaml with the swing hip's twist excess bound at 0.5 rad instead of 1.57 (a trial, not shipped):
# docs/ROBUSTNESS.md#a-side-or-back-hit-below-the-twist-bound
name: paper_swing_twist_bound_0.5
base: paper
blocks:
  pd: !PdTracking {stance_knee_weight_exponent: 1.0, stance_knee_full_weight_share: 0.85, yaw_excess_to_swing_hip: true, swing_twist_excess_bound: 0.5, stance_foot_yaw_damping: 20.0, stance_knee_rise_damping: 300.0}
