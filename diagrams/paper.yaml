# The paper's controller (immersed-biped-walking, sections 5.1-5.4) on the Coros 2010 skeleton:
# square-law reference combiner over speed and liquid height, IPM foot placement only while
# falling with an adaptive per-step offset, gravity-and-buoyancy force-field compensation,
# learned intra-step velocity tuning with recovery steps. The variants (demo, paper_ramp, coros2010,
# ...) name `base: paper` and list only what differs: every ablation is a one-line change (docs/PAPER.md).
name: paper
description: The immersed-walking controller of the paper (combiner, immersed IPM, force-field compensator, learned velocity tuner) in 0.5 m of water.
environment: water_0.5
controllers: [bip_walk_simbicon]
duration: 20.0
target: {sagittal_speed: 0.6, max_speed_rate: 0.5}  # a new speed is approached at 0.5 m/s², not jumped to, so the tuner does not read the command as a push: docs/ROBUSTNESS.md#a-speed-command-that-jumps-is-read-as-a-push
start: {pose: walking, sagittal_velocity: 0.7, at_target_speed: true, approach_speed: 0.6, stance_foot_at_rest: true}  # walks in at 0.6 m/s from a planted stance foot, then moves to the run's targets from 5 s (docs/ROBUSTNESS.md#start-state-the-stance-foot-at-rest)
blocks:
  sensors: !CharacterSensors {}
  gait_phase: !GaitPhase {start_phase: 0.2}
  combiner: !ReferenceCombiner {drag_height_exponent: 1.0}  # a thick liquid blended as the water of the same drag: docs/ROBUSTNESS.md#causes
  pose_targets: !PoseTargets {}
  foot_placement: !ImmersedIpm {alpha: 0.15, beta: 0.03, offset_hold_steps: 2}  # a speed change is not learned as a steady error: docs/CONTROL.md#foot-placement-offset-after-a-speed-change
  swing_ik: !SwingIk {}
  # stance knee weaker where buoyancy carries over 15 % of the weight: docs/PAPER.md#stance-knee-gain-scaled-by-the-weight-on-the-legs;
  # the pelvis yaw the sole cannot hold applied by the swing hip (its twist bounded tighter in shallow liquid), a spinning stance foot damped: docs/ROBUSTNESS.md#causes;
  # the stance knee bent while the COM rises, so a bent landing does not throw the body off the stance foot (same page)
  pd: !PdTracking {stance_knee_weight_exponent: 1.0, stance_knee_full_weight_share: 0.85, yaw_excess_to_swing_hip: true, swing_twist_excess_bound: 1.57, shallow_swing_twist_excess_bound: 0.5, stance_foot_yaw_damping: 20.0, stance_knee_rise_damping: 300.0}
  compensator: !ForceFieldCompensator {drag_gain: 1.0, drag_baseline: 1000.0}  # the swing leg's drag beyond water's fed forward, so the swing foot reaches its placement: an extension (docs/PAPER.md#swing-leg-drag-fed-forward)
  velocity_controller: !LearnedVelocityTuner {coronal_offset_per_stride: true, coronal_lean: 0.06}  # coronal K_off per stride, its lean explicit: docs/PAPER.md#coronal-offset-per-stride-and-coronal-lean
  torque_limiter: !TorqueLimiter {}
  liquid: !LiquidForces {}
  joint_limits: !JointLimits {joints: [pelvis_torso, torso_head]}  # the back and neck held at their limits, so a pelvis spun by the legs takes the torso along: docs/ROBUSTNESS.md#the-pelvis-spins-under-the-torso-joints-past-their-limits
