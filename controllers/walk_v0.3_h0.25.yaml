# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.3_h0.25.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.3_h0.25
description: optimized for 0.3 m/s in 0.25 m of water (eq. 2, weights default)
source: hydrowalk optimize paper (CMA-ES, eq. 2), continued from the gait it replaces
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
    - [0.020067, -0.20070591542122515]
    - [0.538462, 0.17752642455462941]
    - [0.966555, -0.06554607900965778]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.07298931630262907]
    - [0.491639, 0.003353659931597105]
    - [0.993311, 0.13445450259612268]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.46312868561139287]
    - [0.207358, 0.1435462556684557]
    - [0.662207, 0.04120587359945576]
    - [1.0, -0.004337300442146821]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.4070351090751545]
    - [0.22408, 0.8912580877307544]
    - [0.431438, -0.035474374713646464]
    - [0.688963, -0.7077179969214399]
    - [0.986622, -0.7084035798968376]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.07504280085733832]
    - [0.551839, -0.16632156362555708]
    - [1.0, 0.08650108249400494]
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
    - [0.010033, -0.024147401781941698]
    - [0.505017, -0.26326454946611355]
    - [0.986622, -0.046135619051110965]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.14059448028392046]
    - [0.511706, -0.11110567179605457]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.010407029504038049]
    - [0.280602, 0.09522370457596695]
    - [0.99, 0.021251837326235534]
swing_foot:
  height:
  - [0.0, 0.11037728816576058]
  - [0.15, 0.24584337649545765]
  - [0.4, 0.2219758982509268]
  - [0.6880000000000001, 0.06186230781638062]
  - [0.876, 0.008786983267955975]
  - [1.0, 0.031002357903304682]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.133]
  - [0.3, 0.826]
  - [0.5, 0.967]
  - [0.7, 1.0]
  - [1.0, 1.0]
