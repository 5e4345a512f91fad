# Optimized by: hydrowalk optimize paper_optimize --start walk_v0.7_h0.50 --speed 0.7 --water-height 0.75 --out controllers/walk_v0.7_h0.75.yaml --workers 1 --set 'cma: {seed: 1, max_generations: 40}'
# Start: walk_v0.7_h0.50.yaml; seed 1; best fitness 416553; details {"status": "ok", "motion_cost": 416552.5652891299, "penalty": 0.0, "speed_error": 0.00020718202614766756, "recovery_steps": 0, "energy": 1122.824378675113, "drag": 96.6439788308059, "acc": 411998.70758820715, "window_start": 5.43, "max_swing_foot_height": 0.28364603714374115}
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
    - [0.020067, 0.002683698084288054]
    - [0.538462, 0.07277167721434884]
    - [0.966555, 0.058632581015296746]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.02616418395745052]
    - [0.491639, -0.01124071110371722]
    - [0.993311, -0.00022840580051776242]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4179113650497101]
    - [0.207358, 0.08833443216987874]
    - [0.662207, 0.06701673819085499]
    - [1.0, 0.04232666589906987]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.598253222511971]
    - [0.22408, 0.8585207290782061]
    - [0.431438, 0.02209686600622056]
    - [0.688963, -0.7034196816188504]
    - [0.986622, -0.7609706263933914]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.079640444306431]
    - [0.551839, -0.13615853104155026]
    - [1.0, 0.09589843313521433]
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
    - [0.010033, 0.07482760039088689]
    - [0.505017, -0.1113141877628699]
    - [0.986622, -0.002585079512719383]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.06176089579367923]
    - [0.511706, 0.08659315589157528]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.017560419407485754]
    - [0.280602, 0.04536175061140877]
    - [0.99, 0.028031577182346806]
swing_foot:
  height:
  - [0.0, 0.03419241683902528]
  - [0.15, 0.2988243766851715]
  - [0.4, 0.27283834339921975]
  - [0.6535000000000001, 0.15673303614716858]
  - [0.807, -0.02614190434828034]
  - [1.0, -0.04338200475518981]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
