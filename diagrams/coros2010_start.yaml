# The Coros 2010 controller starting from standing still: the !WeightShiftStart block shifts
# the weight towards the left foot in double support, then hands over to the walking blocks,
# which take the first step with the right foot while the target speed ramps from 0 to 0.6 m/s.
base: coros2010
name: coros2010_start
description: Coros 2010 controller on dry ground, starting from standing still (weight shift, then walking at 0.6 m/s).
target:
  sagittal_speed: 0.0
  max_speed_rate: 0.5  # m/s per s: 0 -> 0.6 m/s over 1.2 s once the walk has started
  schedule:
  - {time: 0.6, sagittal_speed: 0.6}
start: {pose: standing, sagittal_velocity: 0.0}
blocks:
  start: !WeightShiftStart {}
  gait_phase: !GaitPhase {start_phase: 0.0}  # the first step starts at the beginning of its phase
