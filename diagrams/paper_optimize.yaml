# The diagram eight of the grid's gaits were optimized in (controllers/provenance/*.json say which,
# and how it differs from paper.yaml): paper.yaml with the PD, velocity tuner and start of those
# runs, and !SingleReference in the combiner slot, kept so that those runs resume and reproduce.
# A new gait for the shipped controller is optimized in paper.yaml itself:
#   hydrowalk optimize paper --start walk_v0.7_h0.50 --speed 0.7 --water-height 0.75 --out controllers/walk_v0.7_h0.75.yaml
base: paper
name: paper_optimize
description: The paper's controller driven by one reference (the optimizer's candidate) instead of the blend of the grid.
start: {at_target_speed: false, approach_speed: null, stance_foot_at_rest: false}  # every body at 0.7 m/s, as the grid was optimized
blocks:
  combiner: !SingleReference {}
  pd: !PdTracking {stance_knee_weight_exponent: 0.0, stance_knee_full_weight_share: 1.0, yaw_excess_to_swing_hip: false, stance_foot_yaw_damping: 0.0}  # constant-gain stance knee, no yaw settings
  velocity_controller: !LearnedVelocityTuner {coronal_offset_per_stride: false, coronal_lean: 0.0}  # the per-step coronal K_off the grid was optimized with, not paper.yaml's stride law (docs/PAPER.md#coronal-offset-per-stride-and-coronal-lean)
