# The paper's controller starting from standing still in 0.5 m of water: !WeightShiftStart
# shifts the weight towards the left foot in double support, then hands over to the
# paper's blocks while the target speed ramps from 0 to 0.6 m/s.
name: paper_start
description: The paper's controller in 0.5 m of water, starting from standing still (weight shift, then walking at 0.6 m/s).
environment: water_0.5
controllers: [bip_walk_simbicon]
duration: 20.0
target:
  sagittal_speed: 0.0
  max_speed_rate: 0.5  # m/s per s: 0 -> 0.6 m/s over 1.2 s once the walk has started
  schedule:
  - {time: 0.6, sagittal_speed: 0.6}
start: {pose: standing, sagittal_velocity: 0.0}
blocks:
  sensors: !CharacterSensors {}
  start: !WeightShiftStart {}
  gait_phase: !GaitPhase {}
  combiner: !ReferenceCombiner {}
  pose_targets: !PoseTargets {}
  foot_placement: !ImmersedIpm {alpha: 0.15, beta: 0.03}
  swing_ik: !SwingIk {}
  pd: !PdTracking {stance_knee_weight_exponent: 2.0, stance_knee_full_weight_share: 0.85}  # stance knee weaker where buoyancy carries over 15 % of the weight: docs/PAPER.md#stance-knee-gain-scaled-by-the-weight-on-the-legs
  compensator: !ForceFieldCompensator {drag_gain: 0.75, drag_baseline: 1000.0}  # the swing leg's drag beyond water's, 3/4 fed forward: an extension (docs/PAPER.md#swing-leg-drag-fed-forward)
  velocity_controller: !LearnedVelocityTuner {coronal_offset_per_stride: true, coronal_lean: 0.06}  # coronal K_off per stride, its lean explicit: docs/PAPER.md#coronal-offset-per-stride-and-coronal-lean
  torque_limiter: !TorqueLimiter {}
  liquid: !LiquidForces {}
