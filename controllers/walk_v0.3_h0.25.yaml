# A CMA-ES optimum of eq. (2): how it was made (diagram, command, seed, generations, score, commit)
# is in controllers/provenance/walk_v0.3_h0.25.json (docs/OPTIMIZATION.md).
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.3_h0.25
description: optimized for 0.3 m/s in 0.25 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
speed: 0.3
water_height: 0.25
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, -0.19798636889921337]
    - [0.538462, 0.19347184517919228]
    - [0.966555, -0.07119961092188581]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.05646729021886692]
    - [0.491639, -0.00906807172076328]
    - [0.993311, 0.1153319191190289]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.47724562810515403]
    - [0.207358, 0.1196922734118577]
    - [0.662207, 0.04596477180035514]
    - [1.0, -0.027443383090913924]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.3982716452012764]
    - [0.22408, 0.8688111354939365]
    - [0.431438, -0.01553360491712432]
    - [0.688963, -0.7055820738003576]
    - [0.986622, -0.7374328001159032]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.06268177419553939]
    - [0.551839, -0.12557652049859572]
    - [1.0, 0.12535389813774309]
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
    - [0.010033, 0.02598282116427319]
    - [0.505017, -0.22098001572431508]
    - [0.986622, -0.03790257850884437]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.1150230795792661]
    - [0.511706, -0.10226078216793583]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.003936249892545587]
    - [0.280602, 0.09742361687440348]
    - [0.99, 0.02108085173852097]
swing_foot:
  height:
  - [0.0, 0.11374140162498816]
  - [0.15, 0.24932713034938306]
  - [0.4, 0.21275221272397188]
  - [0.6880000000000001, 0.08538302700364883]
  - [0.876, -0.010764824101060264]
  - [1.0, 0.012601107949390858]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.133]
  - [0.3, 0.826]
  - [0.5, 0.967]
  - [0.7, 1.0]
  - [1.0, 1.0]
