# The Coros et al. 2010 walking controller: SIMBICON-style character-frame pose
# tracking with constant-gain PD and torque limits, inverted-pendulum foot placement
# driving swing-leg IK, gravity compensation and virtual-force speed control.
# Every block is chosen by tag: swap one line to ablate or replace it (docs/CONTROL.md).
name: coros2010
description: Coros 2010 controller (IPM foot placement, swing IK, gravity compensation, virtual force) on dry ground.
environment: dry
controllers: [bip_walk_simbicon]
duration: 20.0
target: {sagittal_speed: 0.6}
start: {pose: walking, sagittal_velocity: 0.7}
blocks:
  sensors: !CharacterSensors {}
  gait_phase: !GaitPhase {start_phase: 0.2}
  combiner: !SingleReference {}
  pose_targets: !PoseTargets {}
  foot_placement: !LinearIpm {alpha: 0.15, alpha_coronal: 0.12}
  swing_ik: !SwingIk {}
  pd: !PdTracking {}
  compensator: !GravityCompensator {}
  velocity_controller: !VirtualForce {}
  torque_limiter: !TorqueLimiter {}
  liquid: !LiquidForces {}
