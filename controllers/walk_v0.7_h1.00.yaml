# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.7_h1.00.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h1.00
description: optimized for 0.7 m/s in 1.0 m of water (eq. 2, weights default)
source: hydrowalk optimize paper (CMA-ES, eq. 2), continued from the gait it replaces
speed: 0.7
water_height: 1.0
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.0988546563312647]
    - [0.538462, 0.21345239656539183]
    - [0.966555, 0.1881052941890429]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.014101178757356789]
    - [0.491639, 0.07286503960431673]
    - [0.993311, 0.017090626496325825]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.43006504110437077]
    - [0.207358, 0.3378329389631779]
    - [0.662207, 0.17807830768265637]
    - [1.0, 0.08476180234479652]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5763591430860122]
    - [0.22408, 1.016824291179623]
    - [0.431438, -0.06333765231661825]
    - [0.688963, -0.807393922981043]
    - [0.986622, -0.7771587098940499]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.008930982114851764]
    - [0.551839, 0.03547566842170691]
    - [1.0, 0.12720495898588466]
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
    - [0.010033, 0.21524679016126003]
    - [0.505017, -0.1765658931383819]
    - [0.986622, 0.08203505090281528]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.045334911571726866]
    - [0.511706, 0.10753088861990912]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.03184968332891667]
    - [0.280602, 0.07221658654149637]
    - [0.99, -0.06316163303837848]
swing_foot:
  height:
  - [0.0, -0.04703706341201157]
  - [0.15, 0.11224189373901959]
  - [0.4, 0.12451281749364669]
  - [0.6535000000000001, 0.0435013181209661]
  - [0.807, -0.04997598618288928]
  - [1.0, -0.005017477566206852]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
