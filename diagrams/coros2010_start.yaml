# The Coros 2010 controller starting from standing still: the
# !WeightShiftStart block shifts the weight towards the left foot in double support,
# then hands over to the walking blocks, which take the first step with the right foot
# while the target speed ramps from 0 to 0.6 m/s.
name: coros2010_start
description: Coros 2010 controller on dry ground, starting from standing still (weight shift, then walking at 0.6 m/s).
environment: dry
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
  combiner: !SingleReference {}
  pose_targets: !PoseTargets {}
  foot_placement: !LinearIpm {alpha: 0.15, alpha_coronal: 0.12}
  swing_ik: !SwingIk {}
  pd: !PdTracking {}
  compensator: !GravityCompensator {}
  velocity_controller: !VirtualForce {}
  torque_limiter: !TorqueLimiter {}
  liquid: !LiquidForces {}
