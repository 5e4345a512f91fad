# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.3_h0.50.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.3_h0.50
description: optimized for 0.3 m/s in 0.5 m of water (eq. 2, weights default)
source: hydrowalk optimize paper (CMA-ES, eq. 2), continued from the gait it replaces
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
    - [0.020067, -0.01749483998805443]
    - [0.538462, -0.10377904334670965]
    - [0.966555, -0.027448226329454668]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.047120931982311244]
    - [0.491639, 0.09788582187051091]
    - [0.993311, 0.10143377633907986]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.3115437324755475]
    - [0.207358, 0.19065547924713694]
    - [0.662207, 0.017062392706091157]
    - [1.0, 0.0035159852577763516]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5290584937591134]
    - [0.22408, 0.9103509231167547]
    - [0.431438, 0.0174919724547625]
    - [0.688963, -0.7899154566268941]
    - [0.986622, -0.733299797199555]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.18877341377746434]
    - [0.551839, -0.14891949852957556]
    - [1.0, -0.01875009477994309]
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
    - [0.010033, 0.002295870674762675]
    - [0.505017, -0.24088038379128285]
    - [0.986622, -0.11563177592416422]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.009331984276780954]
    - [0.511706, 0.03665091568149007]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.03138242600839748]
    - [0.280602, 0.17103420789210083]
    - [0.99, -0.1431936214308834]
swing_foot:
  height:
  - [0.0, -0.011150067795840532]
  - [0.15, 0.29788569359848255]
  - [0.4, 0.3227951201131917]
  - [0.6535000000000001, 0.1335714060538133]
  - [0.807, -0.04038494451937971]
  - [1.0, -0.030716445402209133]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
