# The paper's controller in 0.5 m of water whose density turns 1.5x at 5 s and viscosity 3x at 10 s.
base: paper
name: paper_liquid
description: The paper's controller in 0.5 m of water, density x1.5 at 5 s, viscosity x3 at 10 s (environments/schedule_liquid.yaml).
environment: schedule_liquid
duration: 30.0
start: {at_target_speed: false, approach_speed: null}  # starts at 0.7 m/s
