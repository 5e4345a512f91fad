# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.7_h0.50.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h0.50
description: optimized for 0.7 m/s in 0.5 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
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
    - [0.020067, 0.03875407642827741]
    - [0.538462, -0.05302451240693559]
    - [0.966555, 0.07857116738189995]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.013454598447890818]
    - [0.491639, 0.03610954876632262]
    - [0.993311, 0.1084711156360928]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4364141513710614]
    - [0.207358, 0.20047006029533615]
    - [0.662207, 0.010191592736979907]
    - [1.0, 0.047874119190241836]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.4742818897978454]
    - [0.22408, 0.9305673977032175]
    - [0.431438, -0.1279213298221226]
    - [0.688963, -0.6992619674562751]
    - [0.986622, -0.7758557905993753]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.1450934507491]
    - [0.551839, -0.15217999230348211]
    - [1.0, 0.05018576201116579]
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
    - [0.010033, 0.03964809856065351]
    - [0.505017, -0.03742280465351927]
    - [0.986622, -0.018894693133010412]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.003730361192765155]
    - [0.511706, -0.09441669933713012]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.017600807825319573]
    - [0.280602, 0.138164175714849]
    - [0.99, -0.017145522208735116]
swing_foot:
  height:
  - [0.0, 0.03366942388819353]
  - [0.15, 0.30679306138855417]
  - [0.4, 0.2745109182387302]
  - [0.6535000000000001, 0.12109212778418699]
  - [0.807, -0.017349878762469358]
  - [1.0, -0.04272509077490146]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
