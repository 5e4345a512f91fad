# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/walk_v0.3_h0.25/start.yaml --speed 0.3 --water-height 0.25 --out controllers/walk_v0.3_h0.25.yaml --workers 1 --set 'cma: {seed: 1, max_generations: 40, stop_after: 6}'
# Start: start.yaml; seed 1; best fitness 1.01276e+10; details {"status": "ok", "motion_cost": 427475.7459101869, "penalty": 10127195118.590187, "speed_error": 0.003815853557705584, "recovery_steps": 0, "energy": 914.0832749518323, "drag": 3.2132166420936166, "acc": 400325.40917389485, "window_start": 6.48, "max_swing_foot_height": 0.2673536680737063}
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.3_h0.25
description: optimized for 0.3 m/s in 0.25 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
speed: 0.3
water_height: 0.25
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.14164750203681614]
    - [0.538462, -0.06378079153181451]
    - [0.966555, -0.01682920545498921]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.028168463353611447]
    - [0.491639, -0.04903937750258889]
    - [0.993311, 0.05436064010649105]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4704771839082025]
    - [0.207358, 0.14762015886547247]
    - [0.662207, -0.09521813381884983]
    - [1.0, -0.09155719260402874]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5465491148566983]
    - [0.22408, 0.9681521765879795]
    - [0.431438, -0.07519842353485957]
    - [0.688963, -0.6893750289147297]
    - [0.986622, -0.8222710457971745]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.022948117425570166]
    - [0.551839, -0.2133545547285758]
    - [1.0, 0.031275659866631944]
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
    - [0.010033, -0.06537746603303993]
    - [0.505017, -0.11351634344106984]
    - [0.986622, 0.009154407723522995]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.09160556491029079]
    - [0.511706, 0.023597754374321083]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.019289868215932187]
    - [0.280602, 0.12114931225967476]
    - [0.99, 0.13899453285930938]
swing_foot:
  height:
  - [0.0, 0.1192871817865691]
  - [0.15, 0.2678052727323756]
  - [0.4, 0.2783279165891533]
  - [0.6535000000000001, 0.21591682822372466]
  - [0.807, 0.11383188883947506]
  - [1.0, -0.04307579950366899]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
