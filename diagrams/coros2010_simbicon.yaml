# SIMBICON walk (Coros et al. 2009 gains and trajectories): reference trajectories,
# constant-gain PD with SIMBICON root control, torque limits. No foot placement,
# gravity compensation or speed control: the baseline the Coros 2010 blocks add to.
name: coros2010_simbicon
description: SIMBICON walk from a mid-stride start (reference trajectories + PD + torque limits).
environment: dry
controllers: [bip_walk_simbicon]
duration: 20.0
target: {sagittal_speed: 0.6}
start: {pose: walking, sagittal_velocity: 0.7}
blocks:
  sensors: !CharacterSensors {}
  gait_phase: !GaitPhase {start_phase: 0.2}
  pose_targets: !PoseTargets {}
  pd: !PdTracking {}
  torque_limiter: !TorqueLimiter {}
