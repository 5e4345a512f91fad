# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/walk_v0.3_h0.50/start.yaml --speed 0.3 --water-height 0.5 --out controllers/walk_v0.3_h0.50.yaml --workers 1 --set 'cma: {seed: 1, max_generations: 40, stop_after: 6}'
# Start: start.yaml; seed 1; best fitness 324251; details {"status": "ok", "motion_cost": 324251.26367233426, "penalty": 0.0, "speed_error": 0.0027430755333833212, "recovery_steps": 0, "energy": 905.0063365089323, "drag": 10.071139811993039, "acc": 300134.7395544925, "window_start": 6.34, "max_swing_foot_height": 0.30026216902037284}
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.3_h0.50
description: optimized for 0.3 m/s in 0.5 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
speed: 0.3
water_height: 0.5
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.10728886703083618]
    - [0.538462, -0.0215204434251362]
    - [0.966555, 0.016733205969223567]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.02753523043939405]
    - [0.491639, 0.006826489089750078]
    - [0.993311, 0.04263976364664679]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.3874862970167914]
    - [0.207358, 0.11051754502898611]
    - [0.662207, -0.0856262363027995]
    - [1.0, -0.04717512028128323]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5839076132662175]
    - [0.22408, 0.8835279920709201]
    - [0.431438, -0.07773885890637768]
    - [0.688963, -0.6575245996309879]
    - [0.986622, -0.831817028846643]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.12796333551484318]
    - [0.551839, -0.21936265255322537]
    - [1.0, 0.00041468464749386605]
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
    - [0.010033, -0.08038640415127979]
    - [0.505017, -0.09590332823776657]
    - [0.986622, 0.06628210283720823]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.07413785563983977]
    - [0.511706, 0.03404282508619462]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.010042345450665232]
    - [0.280602, 0.07919856844255263]
    - [0.99, 0.09243761019985977]
swing_foot:
  height:
  - [0.0, 0.1050072354128183]
  - [0.15, 0.22354634738481122]
  - [0.4, 0.31604946392058153]
  - [0.6535000000000001, 0.15327058186833464]
  - [0.807, 0.0881841956111315]
  - [1.0, -0.03641815161757657]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
