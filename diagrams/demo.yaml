# `make demo`: the paper's controller walking from dry ground down into a short pool 0.5 m deep and
# out again (environments/pool_short.yaml); 16 s at 0.6 m/s ends on dry ground before the far wall.
base: paper
name: demo
description: "`make demo`: the paper's controller walks from dry ground into 0.5 m of water and out again (short pool)."
environment: pool_short
duration: 16.0
start: {at_target_speed: false}  # starts at 0.7 m/s on dry ground
