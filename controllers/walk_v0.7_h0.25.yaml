# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.7_h0.25.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h0.25
description: optimized for 0.7 m/s in 0.25 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
speed: 0.7
water_height: 0.25
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.04312545140257913]
    - [0.538462, -0.05792798354608846]
    - [0.966555, 0.03184875271188577]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.08379165222967691]
    - [0.491639, -0.008856907360029443]
    - [0.993311, 0.14179830829784026]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4360999659184913]
    - [0.207358, 0.2988180370737535]
    - [0.662207, 0.12614579993379488]
    - [1.0, 0.03678050872552391]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.475383234712276]
    - [0.22408, 0.99947651120075]
    - [0.431438, -0.10115572522342309]
    - [0.688963, -0.7878877080101792]
    - [0.986622, -0.7376108197925968]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, 0.02270025539679766]
    - [0.551839, -0.09033941849694568]
    - [1.0, 0.049380054129740475]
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
    - [0.010033, 0.0313590123371187]
    - [0.505017, -0.04500761691784079]
    - [0.986622, -0.0660941386589763]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.11070987034386429]
    - [0.511706, -0.09778267278515362]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.04386634277045072]
    - [0.280602, 0.252615921425633]
    - [0.99, -0.0001195926604922043]
swing_foot:
  height:
  - [0.0, 0.007118535631429685]
  - [0.15, 0.23188680411776671]
  - [0.4, 0.20427965401586354]
  - [0.6535000000000001, 0.1433517110409357]
  - [0.807, 0.009410975623821701]
  - [1.0, -0.011465198525464286]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
