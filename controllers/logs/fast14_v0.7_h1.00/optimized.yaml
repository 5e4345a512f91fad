# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/fast14_v0.7_h1.00/start.yaml --speed 0.7 --water-height 1.0 --config controllers/logs/fast14_v0.7_h1.00/config.yaml --out controllers/logs/fast14_v0.7_h1.00/optimized.yaml --work-dir controllers/logs/fast14_v0.7_h1.00 --workers 1 --set 'cma: {stop_after: 3}'
# Start: start.yaml; seed 1; best fitness 2.22094e+10; details {"status": "ok", "motion_cost": 396389.8649489147, "penalty": 10459521242.412605, "speed_error": 0.03216648696888236, "recovery_steps": 0, "energy": 1005.5887473200136, "drag": 107.59854192042498, "acc": 380240.8202277884, "window_start": 4.89, "max_swing_foot_height": 0.23987607116464413, "extra": [{"speed": 0.8, "fitness": 11749456092.810333, "status": "ok", "speed_error": 0.13986275980500917}]}
# Variant of the diagram's standard controller: lists only what differs.
name: optimized
description: optimized for 0.7 m/s in 1.0 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
speed: 0.7
water_height: 1.0
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.06915238302109664]
    - [0.538462, 0.06391567192892401]
    - [0.966555, 0.010021945099821551]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.005276880077922168]
    - [0.491639, -0.015189656989499908]
    - [0.993311, 0.05904930351578502]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.24178353111014333]
    - [0.207358, 0.3640833127360739]
    - [0.662207, -0.004755882533085596]
    - [1.0, 0.15596088888075954]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.4098577666773535]
    - [0.22408, 0.9869418519745137]
    - [0.431438, -0.1495491902367489]
    - [0.688963, -0.8527648491503038]
    - [0.986622, -0.8627798211275244]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, 0.08159418195708311]
    - [0.551839, -0.08044136403273049]
    - [1.0, 0.11253522478429388]
    feedback:
      axis: sagittal
      cd: 0.2
      cv: 0.2
      d_limits: [-10.0, 10.0]
      v_limits: [-10.0, 10.0]
- joint: pelvis_torso
  frame: character
  components:
  - axis: [0.0, 0.0, 1.0]
    knots:
    - [0.010033, 0.20315833326865795]
    - [0.505017, -0.05075115248950579]
    - [0.986622, 0.05589597097748307]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.14744808565559392]
    - [0.511706, -0.17187569182743523]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.017508084825523948]
    - [0.280602, -0.01616927638783712]
    - [0.99, 0.03931504833984036]
swing_foot:
  height:
  - [0.0, -0.049699630781579004]
  - [0.15, 0.2282789962799726]
  - [0.4, 0.22993603874822557]
  - [0.6535000000000001, 0.03132010432908664]
  - [0.807, -0.013304199058548495]
  - [1.0, -0.03958562847357081]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
