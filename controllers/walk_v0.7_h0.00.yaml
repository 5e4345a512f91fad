# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.7_h0.00.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h0.00
description: optimized for 0.7 m/s in 0.0 m of water (eq. 2, weights default)
source: hydrowalk optimize paper (CMA-ES, eq. 2), continued from the gait it replaces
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
    - [0.020067, 0.021106961313990633]
    - [0.538462, 0.11295589670406771]
    - [0.966555, 0.08488661510322687]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.0376223058777127]
    - [0.491639, -0.04840950984927394]
    - [0.993311, 0.034102944940192656]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.40698816804472826]
    - [0.207358, 0.09337469490933778]
    - [0.662207, 0.018067923614386753]
    - [1.0, -0.03969424925528796]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.6268064756339164]
    - [0.22408, 0.8246746854862014]
    - [0.431438, -0.06414185858631706]
    - [0.688963, -0.6993875677428989]
    - [0.986622, -0.7344847464202425]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.15084395780463655]
    - [0.551839, -0.19524074596010416]
    - [1.0, 0.03312197535397723]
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
    - [0.010033, 0.007962498595159243]
    - [0.505017, -0.06120179256230235]
    - [0.986622, 0.014433209579158824]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.03544594118935257]
    - [0.511706, -0.0044660785122960945]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.1141947162778142]
    - [0.280602, 0.07025369471311593]
    - [0.99, 0.13194381446153985]
swing_foot:
  height:
  - [0.0, 0.046048450456760606]
  - [0.15, 0.06869531164512493]
  - [0.4, 0.08567143694247499]
  - [0.65, 0.03127183386137316]
  - [0.85, 0.00934079533580191]
  - [1.0, -0.04962252589259673]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
