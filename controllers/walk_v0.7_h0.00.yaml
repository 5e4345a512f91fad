# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.7_h0.00.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h0.00
description: optimized for 0.7 m/s in 0.0 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
speed: 0.7
water_height: 0.0
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, 0.011336598383240692]
    - [0.538462, 0.1144673333261067]
    - [0.966555, 0.06225395662725111]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.007225827066108248]
    - [0.491639, -0.09212129117771672]
    - [0.993311, 0.06203308985336019]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4358707149259278]
    - [0.207358, 0.10346412252077782]
    - [0.662207, 0.014867142215912723]
    - [1.0, -0.05721787410185419]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.6204936780523926]
    - [0.22408, 0.8651194049403232]
    - [0.431438, -0.05801766350616839]
    - [0.688963, -0.7159473969631586]
    - [0.986622, -0.7390867417950779]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.1660845386078037]
    - [0.551839, -0.1907940719424361]
    - [1.0, 0.03713724338671779]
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
    - [0.010033, 0.004231165833135382]
    - [0.505017, -0.06940306897824702]
    - [0.986622, 0.010467091237361809]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.03306569017249825]
    - [0.511706, 0.008947628301731248]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.12174626338308032]
    - [0.280602, 0.06781717792562082]
    - [0.99, 0.10935325387676363]
swing_foot:
  height:
  - [0.0, 0.022069118718165946]
  - [0.15, 0.06499202706642337]
  - [0.4, 0.0931774643257919]
  - [0.65, 0.04404702087300412]
  - [0.85, 0.0008705112192572754]
  - [1.0, -0.04974496637115043]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
