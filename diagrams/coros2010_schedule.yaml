# The Coros 2010 controller following a speed schedule: 0.3 -> 0.9 -> 0.5 m/s, switching every 20 s.
name: coros2010_schedule
description: Coros 2010 controller on dry ground with target speed 0.3, 0.9 and 0.5 m/s for 20 s each.
environment: dry
controllers: [bip_walk_simbicon]
duration: 60.0
target:
  sagittal_speed: 0.3
  max_speed_rate: 0.25  # m/s per s: the 0.6 m/s jump becomes a 2.4 s ramp (3/3 runs: 5 steps in a row within 0.05 m/s of the scheduled speed from the 4th step after the switch; docs/CONTROL.md)
  schedule:
  - {time: 20.0, sagittal_speed: 0.9}
  - {time: 40.0, sagittal_speed: 0.5}
start: {pose: walking, sagittal_velocity: 0.7}
blocks:
  sensors: !CharacterSensors {}
  gait_phase: !GaitPhase {start_phase: 0.2}
  pose_targets: !PoseTargets {}
  foot_placement: !LinearIpm {alpha: 0.15, alpha_coronal: 0.12}
  swing_ik: !SwingIk {}
  pd: !PdTracking {}
  compensator: !GravityCompensator {}
  velocity_controller: !VirtualForce {}
  torque_limiter: !TorqueLimiter {}
