# What `hydrowalk optimize` runs to optimize a reference gait for the controller paper.yaml ships:
# diagrams/paper.yaml block for block (its stance-knee setting, its coronal K_off per stride, its
# start at the target speed), with the combiner replaced by !SingleReference so the candidate drives
# the walk alone. diagrams/paper_optimize.yaml keeps the older blocks most of the grid was optimized
# with (controllers/provenance/); tests/test_ablation_files.py checks that this file stays paper.yaml's twin.
#   hydrowalk optimize paper_optimize_shipped --start walk_v0.7_h1.00 --speed 0.7 --water-height 1.0 --out controllers/walk_v0.7_h1.00.yaml
name: paper_optimize_shipped
description: paper.yaml's controller driven by one reference (the optimizer's candidate) instead of the blend of the grid.
environment: water_0.5
controllers: [bip_walk_simbicon]
duration: 20.0
target: {sagittal_speed: 0.6}
start: {pose: walking, sagittal_velocity: 0.7, at_target_speed: true}
blocks:
  sensors: !CharacterSensors {}
  gait_phase: !GaitPhase {start_phase: 0.2}
  combiner: !SingleReference {}
  pose_targets: !PoseTargets {}
  foot_placement: !ImmersedIpm {alpha: 0.15, beta: 0.03}
  swing_ik: !SwingIk {}
  pd: !PdTracking {stance_knee_weight_exponent: 2.0, stance_knee_full_weight_share: 0.85}
  compensator: !ForceFieldCompensator {drag_gain: 0.75, drag_baseline: 1000.0}
  velocity_controller: !LearnedVelocityTuner {coronal_offset_per_stride: true, coronal_lean: 0.06}
  torque_limiter: !TorqueLimiter {}
  liquid: !LiquidForces {}
