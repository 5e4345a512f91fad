# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.7_h0.75.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h0.75
description: optimized for 0.7 m/s in 0.75 m of water (eq. 2, weights default)
source: hydrowalk optimize paper (CMA-ES, eq. 2), continued from the gait it replaces
speed: 0.7
water_height: 0.75
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.03027899412240271]
    - [0.538462, -0.0016443633823358464]
    - [0.966555, -0.06678980260016734]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.00898619300767693]
    - [0.491639, 0.09214597852399886]
    - [0.993311, 0.056736726777018645]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.3738447362360693]
    - [0.207358, 0.34787050926496577]
    - [0.662207, -0.01947997088710334]
    - [1.0, 0.09955014364176079]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5474175683062414]
    - [0.22408, 0.8890247164372644]
    - [0.431438, -0.10902865390262709]
    - [0.688963, -0.7313423130651184]
    - [0.986622, -0.7784865505258687]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.16583552863750584]
    - [0.551839, -0.12288959208790853]
    - [1.0, 0.056245953176592076]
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
    - [0.010033, -0.07394638252834787]
    - [0.505017, -0.15627882092424183]
    - [0.986622, 0.153868608134493]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.05939162959131967]
    - [0.511706, -0.10284678246634389]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.011852304137331076]
    - [0.280602, 0.04086989102106364]
    - [0.99, 0.041987039751611464]
swing_foot:
  height:
  - [0.0, -0.028161557776458252]
  - [0.15, 0.26086076899094074]
  - [0.4, 0.18887794121938525]
  - [0.6535000000000001, 0.11608372826883485]
  - [0.807, -0.0470049343134391]
  - [1.0, 0.029623658650200176]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
