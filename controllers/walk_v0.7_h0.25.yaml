# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.7_h0.25.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h0.25
description: optimized for 0.7 m/s in 0.25 m of water (eq. 2, weights default)
source: hydrowalk optimize paper (CMA-ES, eq. 2), continued from the gait it replaces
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
    - [0.020067, -0.010638544129314295]
    - [0.538462, -0.07016313093649283]
    - [0.966555, 0.021285284655830558]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.1052511252638444]
    - [0.491639, 0.008451353402755843]
    - [0.993311, 0.09576717474340847]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.47099652835656025]
    - [0.207358, 0.28359373254093123]
    - [0.662207, 0.13252666161520937]
    - [1.0, 0.03179303108006446]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5046258503654755]
    - [0.22408, 0.9582729888313422]
    - [0.431438, -0.10760419021127825]
    - [0.688963, -0.7955689511272137]
    - [0.986622, -0.7149349349163318]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, 0.000701914470443557]
    - [0.551839, -0.09378806886313586]
    - [1.0, 0.03182241940283459]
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
    - [0.010033, 0.032203311016997006]
    - [0.505017, -0.03335096659185452]
    - [0.986622, -0.08810721010096884]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.13360509577791607]
    - [0.511706, -0.07975023851902362]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.053916590722783986]
    - [0.280602, 0.27063371606555164]
    - [0.99, -0.013794684016801843]
swing_foot:
  height:
  - [0.0, 0.004660631270720291]
  - [0.15, 0.21317062586047025]
  - [0.4, 0.19892165801614592]
  - [0.6535000000000001, 0.15395930102123068]
  - [0.807, -0.004325078172822065]
  - [1.0, -0.018116821206188495]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
