# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.3_h1.00.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.3_h1.00
description: optimized for 0.3 m/s in 1.0 m of water (eq. 2, weights default)
source: hydrowalk optimize paper (CMA-ES, eq. 2), continued from the gait it replaces
speed: 0.3
water_height: 1.0
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.08193155994677478]
    - [0.538462, -0.19264092884361078]
    - [0.966555, -0.038384134779213874]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.03272745876406736]
    - [0.491639, -0.05917802551708991]
    - [0.993311, 0.15664938806621648]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4875685455472228]
    - [0.207358, 0.23593617473097264]
    - [0.662207, 0.10006220035972554]
    - [1.0, -0.02679662139903887]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.6114633794472384]
    - [0.22408, 0.9886369026692753]
    - [0.431438, 0.0124747986110476]
    - [0.688963, -0.8099703627218765]
    - [0.986622, -0.7475386097125943]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.0956862604928687]
    - [0.551839, -0.14086822276242414]
    - [1.0, 0.001109506530465619]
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
    - [0.010033, -0.2118836932653436]
    - [0.505017, -0.240956871682781]
    - [0.986622, 0.1477625912324727]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.027689473254799916]
    - [0.511706, 0.03064394024268627]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.0317926983581077]
    - [0.280602, 0.13958336428489013]
    - [0.99, -0.08945275903842416]
swing_foot:
  height:
  - [0.0, 0.14523570984585352]
  - [0.15, 0.13182092848895982]
  - [0.4, 0.1535949419417998]
  - [0.6535000000000001, 0.1312076049489861]
  - [0.807, 0.07584521710716724]
  - [1.0, -0.04572925493930277]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
