# What `hydrowalk optimize` runs to optimize one reference gait of the paper's grid (section 6):
# paper.yaml with the combiner replaced by !SingleReference, so the candidate reference
# (put in place of the first controller by the optimizer) drives the walk alone instead of being
# overwritten by the grid blend, and with the PD, velocity tuner and start the committed grid was
# optimized with (its checkpoints resume with it). Start it from a variant, e.g.
#   hydrowalk optimize paper_optimize --start walk_v0.7_h0.50 --speed 0.7 --water-height 0.75 --out controllers/walk_v0.7_h0.75.yaml
base: paper
name: paper_optimize
description: The paper's controller driven by one reference (the optimizer's candidate) instead of the blend of the grid.
start: {at_target_speed: false, approach_speed: null, stance_foot_at_rest: false}  # every body at 0.7 m/s, as the grid was optimized
blocks:
  combiner: !SingleReference {}
  pd: !PdTracking {stance_knee_weight_exponent: 0.0, stance_knee_full_weight_share: 1.0, yaw_excess_to_swing_hip: false, stance_foot_yaw_damping: 0.0}  # constant-gain stance knee, no yaw settings
  velocity_controller: !LearnedVelocityTuner {coronal_offset_per_stride: false, coronal_lean: 0.0}  # the per-step coronal K_off the grid was optimized with, not paper.yaml's stride law (docs/PAPER.md#coronal-offset-per-stride-and-coronal-lean)
