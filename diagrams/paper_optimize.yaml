# The blocks eight of the grid's gaits were optimized in (controllers/provenance/): the paper's stance
# knee, per-step coronal K_off and a 0.7 m/s start, with !SingleReference, so the candidate reference
# (put in place of the first controller by the optimizer) drives the walk alone instead of being
# overwritten by the grid blend. Start it from a variant, e.g.
#   hydrowalk optimize paper_optimize --start walk_v0.7_h0.50 --speed 0.7 --water-height 0.75 --out controllers/walk_v0.7_h0.75.yaml
name: paper_optimize
description: The paper's controller driven by one reference (the optimizer's candidate) instead of the blend of the grid.
environment: water_0.5
controllers: [bip_walk_simbicon]
duration: 20.0
target: {sagittal_speed: 0.6}
start: {pose: walking, sagittal_velocity: 0.7}
blocks:
  sensors: !CharacterSensors {}
  gait_phase: !GaitPhase {start_phase: 0.2}
  combiner: !SingleReference {}
  pose_targets: !PoseTargets {}
  foot_placement: !ImmersedIpm {alpha: 0.15, beta: 0.03}
  swing_ik: !SwingIk {}
  pd: !PdTracking {}
  compensator: !ForceFieldCompensator {drag_gain: 0.75, drag_baseline: 1000.0}  # the swing leg's drag beyond water's, 3/4 fed forward: an extension (docs/PAPER.md#swing-leg-drag-fed-forward)
  velocity_controller: !LearnedVelocityTuner {}  # the per-step coronal K_off the grid was optimized with, not paper.yaml's stride law (docs/PAPER.md#coronal-offset-per-stride-and-coronal-lean)
  torque_limiter: !TorqueLimiter {}
  liquid: !LiquidForces {}
