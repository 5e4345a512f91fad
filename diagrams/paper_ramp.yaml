# The paper's controller walking from dry ground into a pool 0.5 m deep and out again
# (environments/pool_ramp.yaml: dry 0-3 m, ramp down to 0.5 m by 6 m, deep to 14 m, ramp out
# by 17 m; the far wall is at 22 m: 32 s at 0.6 m/s ends about 1.5 m before it (a 35 s run reached it)). The combiner blends the
# references by the liquid height under the pelvis; the ImmersedIpm offset re-adapts on the way.
name: paper_ramp
description: The paper's controller walking from dry ground into 0.5 m of water along a pool ramp and out again.
environment: pool_ramp
controllers: [bip_walk_simbicon]
duration: 32.0
target: {sagittal_speed: 0.6}
start: {pose: walking, sagittal_velocity: 0.7}
blocks:
  sensors: !CharacterSensors {}
  gait_phase: !GaitPhase {start_phase: 0.2}
  combiner: !ReferenceCombiner {}
  pose_targets: !PoseTargets {}
  foot_placement: !ImmersedIpm {alpha: 0.15, beta: 0.03}
  swing_ik: !SwingIk {}
  pd: !PdTracking {stance_knee_weight_exponent: 2.0, stance_knee_full_weight_share: 0.85}  # stance knee weaker where buoyancy carries over 15 % of the weight: docs/PAPER.md#stance-knee-gain-scaled-by-the-weight-on-the-legs
  compensator: !ForceFieldCompensator {drag_gain: 0.75, drag_baseline: 1000.0}  # the swing leg's drag beyond water's, 3/4 fed forward: an extension (docs/PAPER.md#swing-leg-drag-fed-forward)
  velocity_controller: !LearnedVelocityTuner {coronal_offset_per_stride: true, coronal_lean: 0.06}  # coronal K_off per stride, its lean explicit: docs/PAPER.md#coronal-offset-per-stride-and-coronal-lean
  torque_limiter: !TorqueLimiter {}
  liquid: !LiquidForces {}
