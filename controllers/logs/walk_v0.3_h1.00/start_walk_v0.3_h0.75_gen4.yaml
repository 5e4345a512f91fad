# Optimized by: hydrowalk optimize paper_optimize --start walk_v0.3_h0.50 --speed 0.3 --water-height 0.75 --out controllers/walk_v0.3_h0.75.yaml --workers 1 --set 'cma: {seed: 1, max_generations: 40}' --resume
# Start: walk_v0.3_h0.50.yaml; seed 1; best fitness 310914; details {"status": "ok", "motion_cost": 310914.0916649402, "penalty": 0.0, "speed_error": 0.0020704704824311415, "recovery_steps": 0, "energy": 918.888113551997, "drag": 42.264058755555254, "acc": 303919.216154361, "window_start": 6.54, "max_swing_foot_height": 0.3080920956781078}
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.3_h0.75
description: optimized for 0.3 m/s in 0.75 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from walk_v0.3_h0.50.yaml
speed: 0.3
water_height: 0.75
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.06168004593074592]
    - [0.538462, -0.06067426314466219]
    - [0.966555, -0.08100121922023687]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.0654508804420578]
    - [0.491639, -0.03887259163041481]
    - [0.993311, 0.11010683519033501]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.44545908745923507]
    - [0.207358, 0.08916519919494263]
    - [0.662207, 0.09497956466658042]
    - [1.0, -0.01315095746290555]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.582242954135038]
    - [0.22408, 0.8470798581215251]
    - [0.431438, -0.13450393643259284]
    - [0.688963, -0.7469168903770974]
    - [0.986622, -0.7871418552625229]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.17896217463116595]
    - [0.551839, -0.10737249123024217]
    - [1.0, 0.045512168975804734]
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
    - [0.010033, -0.06049151647839253]
    - [0.505017, -0.16318254249005862]
    - [0.986622, 0.09158745888298822]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.1258331184839107]
    - [0.511706, 0.08847864241466487]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.04225523384717632]
    - [0.280602, 0.02073894774686101]
    - [0.99, -0.020052267059596493]
swing_foot:
  height:
  - [0.0, 0.0809612883214251]
  - [0.15, 0.17462039893774625]
  - [0.4, 0.3158345296374115]
  - [0.6535000000000001, 0.19180012456865633]
  - [0.807, 0.11995574366081826]
  - [1.0, -0.04298287967500895]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
