# Optimized by: hydrowalk optimize paper_optimize --start walk_v0.7_h0.50 --speed 0.7 --water-height 0.75 --out controllers/walk_v0.7_h0.75.yaml --workers 1 --set 'cma: {seed: 1, max_generations: 40}' --resume
# Start: walk_v0.7_h0.50.yaml; seed 1; best fitness 264974; details {"status": "ok", "motion_cost": 264973.9138766389, "penalty": 0.0, "speed_error": 2.854848200350979e-05, "recovery_steps": 0, "energy": 1058.9366488426967, "drag": 91.28925834724629, "acc": 259737.16147874045, "window_start": 5.25, "max_swing_foot_height": 0.21986452153818267}
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h0.75
description: optimized for 0.7 m/s in 0.75 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from walk_v0.7_h0.50.yaml
speed: 0.7
water_height: 0.75
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.011225330433758486]
    - [0.538462, 0.07559344698033772]
    - [0.966555, -0.058013663169170504]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.0013331517289427797]
    - [0.491639, 0.04328425485546949]
    - [0.993311, -0.018088360919031207]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.39163854791093927]
    - [0.207358, 0.17544484359808404]
    - [0.662207, -0.01307469504372926]
    - [1.0, 0.13043520563385796]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.4901394982605998]
    - [0.22408, 0.8660775898883665]
    - [0.431438, -0.06638256918852303]
    - [0.688963, -0.7470007313769592]
    - [0.986622, -0.82621781818558]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.18262217352945606]
    - [0.551839, -0.07690819220426617]
    - [1.0, 0.0945031297056797]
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
    - [0.010033, 0.04074279372374164]
    - [0.505017, -0.1180408727835744]
    - [0.986622, 0.07533281196594349]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.04769926228505591]
    - [0.511706, -0.1077917317919145]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.05439481070435313]
    - [0.280602, 0.011050658344585212]
    - [0.99, -0.003470145335133029]
swing_foot:
  height:
  - [0.0, 0.01015418036114293]
  - [0.15, 0.16583285832483907]
  - [0.4, 0.21150637695560826]
  - [0.6535000000000001, 0.10147356421181132]
  - [0.807, -0.026558800185172645]
  - [1.0, -0.04289344970138545]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
