# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.3_h0.00.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.3_h0.00
description: optimized for 0.3 m/s in 0.0 m of water (eq. 2, weights default)
source: hydrowalk optimize paper (CMA-ES, eq. 2), continued from the gait it replaces
speed: 0.3
water_height: 0.0
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, 0.04643944300166635]
    - [0.538462, 0.10592146242585632]
    - [0.966555, 0.03068271695901341]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.04378933265776868]
    - [0.491639, 0.007405682759696075]
    - [0.993311, 0.018134461656776305]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4316390855894094]
    - [0.207358, 0.1930038492265949]
    - [0.662207, 0.10249985644296798]
    - [1.0, -0.09715352418240153]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5506218937199399]
    - [0.22408, 0.9189195680049256]
    - [0.431438, -0.00035655132472996176]
    - [0.688963, -0.7857850251853672]
    - [0.986622, -0.7945849936493248]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.14109737790439056]
    - [0.551839, -0.1673296438768282]
    - [1.0, 0.11758613825659885]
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
    - [0.010033, -0.032027067840854184]
    - [0.505017, -0.03335577587626544]
    - [0.986622, -0.11043890455926059]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.01804140302734461]
    - [0.511706, 0.06388316339177333]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.04198666534751399]
    - [0.280602, -0.03817786699646656]
    - [0.99, 0.04317804395450494]
swing_foot:
  height:
  - [0.0, 0.03656548664675867]
  - [0.15, 0.14571154462960775]
  - [0.4, 0.17212059944233615]
  - [0.65, 0.05493182281013101]
  - [0.85, 0.028153810377419944]
  - [1.0, -0.031804737156493665]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
