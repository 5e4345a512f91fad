# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.3_h0.75.json (docs/OPTIMIZATION.md).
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
    - [0.020067, -0.05527498536144738]
    - [0.538462, -0.09799538008735054]
    - [0.966555, -0.05822815760155026]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.027676557666358736]
    - [0.491639, 0.06115640058349432]
    - [0.993311, 0.14057643480515689]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4969295275700304]
    - [0.207358, 0.18165839624624525]
    - [0.662207, 0.10460143806464525]
    - [1.0, 0.018730752620477107]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.6169467068724621]
    - [0.22408, 0.8059858676335688]
    - [0.431438, -0.07692224314754319]
    - [0.688963, -0.7655122030821843]
    - [0.986622, -0.779203012756611]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.08317793904009226]
    - [0.551839, -0.19797121767661305]
    - [1.0, -0.03669746693086656]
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
    - [0.010033, -0.11242415534239034]
    - [0.505017, -0.11342467371626695]
    - [0.986622, 0.021409820908670527]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.07037664001561979]
    - [0.511706, 0.12288112523629019]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.02710407717686581]
    - [0.280602, -0.03207523226711076]
    - [0.99, 0.04360728000415695]
swing_foot:
  height:
  - [0.0, 0.05622155553828288]
  - [0.15, 0.15022014148408144]
  - [0.4, 0.31152836695584346]
  - [0.6535000000000001, 0.15980302025365578]
  - [0.807, 0.09476945596341857]
  - [1.0, -0.031067158762172475]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
