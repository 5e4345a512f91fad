# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.3_h0.50.json (docs/OPTIMIZATION.md).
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
    - [0.020067, 0.004834560369640459]
    - [0.538462, -0.10539758789514911]
    - [0.966555, -0.023716634798020025]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.04598443703728673]
    - [0.491639, 0.08803902920951612]
    - [0.993311, 0.11504744551563256]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.3132339088689695]
    - [0.207358, 0.1966027819508746]
    - [0.662207, 0.008716248280440625]
    - [1.0, -0.012179648480832958]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5481672975793144]
    - [0.22408, 0.8986325130862608]
    - [0.431438, -0.023824468625621834]
    - [0.688963, -0.7604917204466705]
    - [0.986622, -0.716695996089076]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.1711614490049938]
    - [0.551839, -0.14333740454810462]
    - [1.0, -0.051207938649050405]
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
    - [0.010033, 0.0020288096368330753]
    - [0.505017, -0.2269860994050934]
    - [0.986622, -0.12806823464353823]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.021328468526379346]
    - [0.511706, 0.014181900081915132]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.02527686578888951]
    - [0.280602, 0.14325757836061823]
    - [0.99, -0.12996621988254162]
swing_foot:
  height:
  - [0.0, -0.046211067633420644]
  - [0.15, 0.28139330533986]
  - [0.4, 0.30970294429129497]
  - [0.6535000000000001, 0.13459522139654825]
  - [0.807, -0.03296776632703605]
  - [1.0, -0.01843162499931366]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
