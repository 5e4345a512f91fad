# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.7_h0.75.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h0.75
description: optimized for 0.7 m/s in 0.75 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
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
    - [0.020067, -0.027559447600390922]
    - [0.538462, 0.014301057242227008]
    - [0.966555, -0.07244333451239536]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.007535833076085222]
    - [0.491639, 0.07972424687163848]
    - [0.993311, 0.03761414329992487]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.38796167872983045]
    - [0.207358, 0.32401652700836775]
    - [0.662207, -0.014721072686203963]
    - [1.0, 0.0764440609929937]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5386541044323634]
    - [0.22408, 0.8665777642004465]
    - [0.431438, -0.08908788410610495]
    - [0.688963, -0.7292063899440362]
    - [0.986622, -0.8075157707449343]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.15347450197570692]
    - [0.551839, -0.08214454896094718]
    - [1.0, 0.09509876882033022]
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
    - [0.010033, -0.023816159582132988]
    - [0.505017, -0.11399428718244337]
    - [0.986622, 0.16210164867675958]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.03382022888666531]
    - [0.511706, -0.09400189283822515]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.005381524525838614]
    - [0.280602, 0.04306980331950017]
    - [0.99, 0.0418160541638969]
swing_foot:
  height:
  - [0.0, -0.025881679709275147]
  - [0.15, 0.26434452284486615]
  - [0.4, 0.17965425569243032]
  - [0.6535000000000001, 0.13960444745610306]
  - [0.807, -0.04990878193247881]
  - [1.0, 0.011222408696286351]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
