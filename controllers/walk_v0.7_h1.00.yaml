# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.7_h1.00.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h1.00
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
    - [0.020067, -0.13134156360452953]
    - [0.538462, 0.2256875439557962]
    - [0.966555, 0.1986687622450981]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.007358294276810706]
    - [0.491639, 0.055556778841531436]
    - [0.993311, 0.06312176005075762]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.39516847866630184]
    - [0.207358, 0.35305724349600015]
    - [0.662207, 0.17169744600124187]
    - [1.0, 0.08974927999025596]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5471165274328127]
    - [0.22408, 1.0580278135490309]
    - [0.431438, -0.056889187328763094]
    - [0.688963, -0.7997126798640084]
    - [0.986622, -0.7998345947703149]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, 0.013067358811502339]
    - [0.551839, 0.03892431878789708]
    - [1.0, 0.14476259371279054]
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
    - [0.010033, 0.2144024914813817]
    - [0.505017, -0.18822254346436815]
    - [0.986622, 0.10404812234480781]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.06823013700577865]
    - [0.511706, 0.08949845435377911]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.021799435376583406]
    - [0.280602, 0.05419879190157775]
    - [0.99, -0.04948654168206884]
swing_foot:
  height:
  - [0.0, -0.04640852642247713]
  - [0.15, 0.13095807199631604]
  - [0.4, 0.1298708134933643]
  - [0.6535000000000001, 0.032893728140671104]
  - [0.807, -0.048715935292931604]
  - [1.0, 0.002785359944895113]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
