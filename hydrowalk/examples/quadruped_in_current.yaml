# A four-legged model from an SDFormat file (models/quadruped.sdf), not built by hydrowalk, standing in
# 0.35 m of water that flows at 0.5 m/s along +x, its joints held by a PD controller. Shins are under
# water, thighs partly: buoyancy lightens the feet and drag pushes downstream. The thighs get finer drag
# elements (they cross the surface).
name: quadruped_in_current
description: "a quadruped stands in a flowing pool: buoyancy and drag on each leg"
models: [models/quadruped.sdf]
starts:
  quadruped: {position: [0.0, 0.0, 0.5705], kp: 400.0, kd: 2.0}
liquid: {height: 0.35, density: 1000.0, viscosity: 1.0, current: [0.5, 0.0, 0.0]}
liquid_forces:
  geometry: proximity
  element_size: 0.01
  body_options:
    front_left_thigh: {element_size: 0.004}
    front_right_thigh: {element_size: 0.004}
    hind_left_thigh: {element_size: 0.004}
    hind_right_thigh: {element_size: 0.004}
ground: true
friction: 0.8
duration: 3.0
time_step: 0.001
sample_period: 0.01
