# The paper's controller following a speed schedule in 0.25 m of water: 0.3 -> 0.7 -> 0.4 m/s.
base: paper
name: paper_schedule
description: The paper's controller in 0.25 m of water with target speed 0.3, 0.7 and 0.4 m/s for 20 s each.
environment: water_0.25
duration: 60.0
target:
  sagittal_speed: 0.3
  schedule:
  - {time: 20.0, sagittal_speed: 0.7}
  - {time: 40.0, sagittal_speed: 0.4}
start: {at_target_speed: false, approach_speed: null}  # starts at 0.7 m/s
