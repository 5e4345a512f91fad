# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.3_h0.75.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.3_h0.75
description: optimized for 0.3 m/s in 0.75 m of water (eq. 2, weights default)
source: hydrowalk optimize paper (CMA-ES, eq. 2), continued from the gait it replaces
speed: 0.3
water_height: 0.75
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.02278807808818254]
    - [0.538462, -0.1102305274777549]
    - [0.966555, -0.06879162565760547]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.0062170846321912415]
    - [0.491639, 0.07846466134627961]
    - [0.993311, 0.09454530125072509]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.5318260900080993]
    - [0.207358, 0.166434091713423]
    - [0.662207, 0.11098229974605973]
    - [1.0, 0.01374327497501766]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.6461893225256616]
    - [0.22408, 0.764782345264161]
    - [0.431438, -0.08337070813539835]
    - [0.688963, -0.7731934461992188]
    - [0.986622, -0.7565271278803459]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.10517627996644635]
    - [0.551839, -0.20141986804280324]
    - [1.0, -0.05425510165777245]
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
    - [0.010033, -0.11157985666251204]
    - [0.505017, -0.10176802339028068]
    - [0.986622, -0.0006032505333220077]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.047481414581568]
    - [0.511706, 0.14091355950242018]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.01705382922453255]
    - [0.280602, -0.01405743762719213]
    - [0.99, 0.029932188647847312]
swing_foot:
  height:
  - [0.0, 0.053763651177573486]
  - [0.15, 0.13150396322678498]
  - [0.4, 0.30617037095612587]
  - [0.6535000000000001, 0.17041061023395077]
  - [0.807, 0.08093559248175979]
  - [1.0, -0.03563539146533985]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
