# The paper's controller starting from standing still in 0.5 m of water: !WeightShiftStart
# shifts the weight towards the left foot in double support, then hands over to the
# paper's blocks while the target speed ramps from 0 to 0.6 m/s.
base: paper
name: paper_start
description: The paper's controller in 0.5 m of water, starting from standing still (weight shift, then walking at 0.6 m/s).
target:
  sagittal_speed: 0.0
  max_speed_rate: 0.5  # m/s per s: 0 -> 0.6 m/s over 1.2 s once the walk has started
  schedule:
  - {time: 0.6, sagittal_speed: 0.6}
start: {pose: standing, sagittal_velocity: 0.0, at_target_speed: false, approach_speed: null}
blocks:
  start: !WeightShiftStart {}
  gait_phase: !GaitPhase {start_phase: 0.0}  # the first step starts at the beginning of its phase
