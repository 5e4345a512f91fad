# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.3_h1.00.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.3_h1.00
description: optimized for 0.3 m/s in 1.0 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start_walk_v0.3_h0.75_gen4.yaml
speed: 0.3
water_height: 1.0
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.12295502880392367]
    - [0.538462, -0.20435418714901024]
    - [0.966555, -0.046974684425078864]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.020587433893833235]
    - [0.491639, -0.06130249327567626]
    - [0.993311, 0.18716323277928426]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4716678745906344]
    - [0.207358, 0.24342502301666724]
    - [0.662207, 0.09738120291637449]
    - [1.0, -0.0508380567233401]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.6057683282457773]
    - [0.22408, 0.9833874635360502]
    - [0.431438, 0.0069447088263925455]
    - [0.688963, -0.7953046327493557]
    - [0.986622, -0.7642590698573449]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.12655416616701956]
    - [0.551839, -0.15604471537195538]
    - [1.0, -0.016589139872883407]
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
    - [0.010033, -0.19433756940918592]
    - [0.505017, -0.2236006119690106]
    - [0.986622, 0.1765810122798959]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.052335343350713694]
    - [0.511706, 0.03572771234649614]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.003794813352575064]
    - [0.280602, 0.15522218438338392]
    - [0.99, -0.08070223757128377]
swing_foot:
  height:
  - [0.0, 0.1433271305675701]
  - [0.15, 0.11339114962587411]
  - [0.4, 0.1523798848682255]
  - [0.6535000000000001, 0.1269849185126876]
  - [0.807, 0.07551465026609742]
  - [1.0, -0.046702199608372234]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
