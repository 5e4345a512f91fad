# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.7_h0.50.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h0.50
description: optimized for 0.7 m/s in 0.5 m of water (eq. 2, weights default)
source: hydrowalk optimize paper (CMA-ES, eq. 2), continued from the gait it replaces
speed: 0.7
water_height: 0.5
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, 0.02841218726987285]
    - [0.538462, -0.07296508011705355]
    - [0.966555, 0.08354716615962725]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.019387449305481287]
    - [0.491639, 0.04601383714749077]
    - [0.993311, 0.10497702514376744]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4561410400662008]
    - [0.207358, 0.20474078503284135]
    - [0.662207, 0.054006134994729796]
    - [1.0, 0.00994636737716028]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.4613433538697027]
    - [0.22408, 0.9485974454249738]
    - [0.431438, -0.07735386755496589]
    - [0.688963, -0.7042347640194886]
    - [0.986622, -0.774982391630414]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.14961984168541645]
    - [0.551839, -0.12555018431485232]
    - [1.0, 0.04443945210731578]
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
    - [0.010033, 0.05324987790288004]
    - [0.505017, -0.04381902651651064]
    - [0.986622, -0.04434666359957979]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.010001521371101232]
    - [0.511706, -0.08435265712291846]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.043466254998770146]
    - [0.280602, 0.1359551523496797]
    - [0.99, -0.029493245806514932]
swing_foot:
  height:
  - [0.0, 0.04492510307325294]
  - [0.15, 0.3116080063595151]
  - [0.4, 0.28012446536849767]
  - [0.6535000000000001, 0.11962980744935248]
  - [0.807, 0.004016424676812243]
  - [1.0, -0.03963307544018212]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
