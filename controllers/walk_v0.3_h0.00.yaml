# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.3_h0.00.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.3_h0.00
description: optimized for 0.3 m/s in 0.0 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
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
    - [0.020067, 0.05678133216007091]
    - [0.538462, 0.12586203013597427]
    - [0.966555, 0.025706718181286115]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.04972218351535915]
    - [0.491639, -0.0024986056214720727]
    - [0.993311, 0.021628552149101664]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.41191219689426994]
    - [0.207358, 0.1887331244890897]
    - [0.662207, 0.05868531418521809]
    - [1.0, -0.05922577236931997]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5635604296480825]
    - [0.22408, 0.9008895202831693]
    - [0.431438, -0.05092401359188667]
    - [0.688963, -0.7808122286221537]
    - [0.986622, -0.795458392618286]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.1365709869680741]
    - [0.551839, -0.193959451865458]
    - [1.0, 0.12333244816044886]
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
    - [0.010033, -0.04562884718308072]
    - [0.505017, -0.026959554013274073]
    - [0.986622, -0.08498693409269122]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.024312563205680687]
    - [0.511706, 0.053819121177561664]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.016121218174063416]
    - [0.280602, -0.03596884363129724]
    - [0.99, 0.055525767552284756]
swing_foot:
  height:
  - [0.0, 0.025309807461699252]
  - [0.15, 0.14089659965864687]
  - [0.4, 0.1665070523125687]
  - [0.65, 0.056394143144965526]
  - [0.85, 0.004945951134639059]
  - [1.0, -0.035989774029019275]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
