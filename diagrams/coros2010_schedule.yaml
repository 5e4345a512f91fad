# The Coros 2010 controller following a speed schedule: 0.3 -> 0.9 -> 0.5 m/s, switching every 20 s,
# with one reference and no liquid block.
base: coros2010
name: coros2010_schedule
description: Coros 2010 controller on dry ground with target speed 0.3, 0.9 and 0.5 m/s for 20 s each.
duration: 60.0
target:
  sagittal_speed: 0.3
  max_speed_rate: 0.25  # m/s per s: the 0.6 m/s jump becomes a 2.4 s ramp (3/3 runs: 5 steps in a row within 0.05 m/s of the scheduled speed from the 4th step after the switch; docs/CONTROL.md)
  schedule:
  - {time: 20.0, sagittal_speed: 0.9}
  - {time: 40.0, sagittal_speed: 0.5}
blocks:
  combiner: null
  liquid: null
