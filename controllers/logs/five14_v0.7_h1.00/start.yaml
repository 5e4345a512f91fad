# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/five14_v0.7_h0.75/start.yaml --speed 0.7 --water-height 0.75 --out controllers/logs/five14_v0.7_h0.75/optimized.yaml --work-dir controllers/logs/five14_v0.7_h0.75 --workers 2 --set 'cma: {seed: 1, max_generations: 40, stop_after: 3}' --set 'post_window_time: 0.5'
# Start: start.yaml; seed 1; best fitness 404378; details {"status": "ok", "motion_cost": 404378.3010872295, "penalty": 0.0, "speed_error": 0.0013367353058203468, "recovery_steps": 0, "energy": 1153.7366580882187, "drag": 101.54132566161249, "acc": 399058.84940163954, "window_start": 5.5, "max_swing_foot_height": 0.25141346745620263}
# Variant of the diagram's standard controller: lists only what differs.
name: optimized
description: optimized for 0.7 m/s in 0.75 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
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
    - [0.020067, -0.07636639423165496]
    - [0.538462, 0.11913816006308936]
    - [0.966555, -0.043174067269353154]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.04304359972439312]
    - [0.491639, 0.07474078576130488]
    - [0.993311, 0.22241338084904824]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4889688998433215]
    - [0.207358, 0.25707840813811766]
    - [0.662207, -0.04243892338518467]
    - [1.0, 0.021181675438703446]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5736264039333898]
    - [0.22408, 0.8848969523883887]
    - [0.431438, -0.2638080780517137]
    - [0.688963, -0.6541464588465038]
    - [0.986622, -0.6720867002010014]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.027829238588156086]
    - [0.551839, -0.20659075287463158]
    - [1.0, 0.06797912338777837]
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
    - [0.010033, -0.10431898632823272]
    - [0.505017, -0.1202471238739449]
    - [0.986622, -0.16186173522540256]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.07900547197908872]
    - [0.511706, 0.12064011087390042]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.02270390731776429]
    - [0.280602, 0.24505840303704124]
    - [0.99, 0.07478469777146213]
swing_foot:
  height:
  - [0.0, -0.01769047283602198]
  - [0.15, 0.2616308741047561]
  - [0.4, 0.26988520118546333]
  - [0.65, 0.1562361837565916]
  - [0.85, -0.03628796942814233]
  - [1.0, -0.031579705775913305]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
