# Optimized by: hydrowalk optimize paper_optimize --start walk_v0.7_h0.75 --speed 0.7 --water-height 1.0 --out controllers/walk_v0.7_h1.00.yaml --workers 1 --set 'cma: {seed: 1, max_generations: 40}'
# Start: walk_v0.7_h0.75.yaml; seed 1; best fitness 379888; details {"status": "ok", "motion_cost": 379888.2846860721, "penalty": 0.0, "speed_error": 0.00011697811251443202, "recovery_steps": 0, "energy": 1017.2948377261042, "drag": 111.8377957453387, "acc": 372045.6545729474, "window_start": 4.83, "max_swing_foot_height": 0.1767191521397349}
# Variant of the diagram's standard controller: lists only what differs.
name: walk_v0.7_h1.00
description: optimized for 0.7 m/s in 1.0 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from walk_v0.7_h0.75.yaml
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
    - [0.020067, -0.10005165971711337]
    - [0.538462, 0.07312450260039796]
    - [0.966555, 0.01582122249615491]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.01404986963430196]
    - [0.491639, 0.03150636764106707]
    - [0.993311, 0.08570052803184319]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.31311197083715786]
    - [0.207358, 0.27568434846213835]
    - [0.662207, 0.019013058333717404]
    - [1.0, 0.13208004396786133]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.4609528622640504]
    - [0.22408, 0.9472147571908858]
    - [0.431438, -0.05588938525010386]
    - [0.688963, -0.898796540062277]
    - [0.986622, -0.8610113861994979]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.023938544117234548]
    - [0.551839, -0.015113027202523738]
    - [1.0, 0.10871609933214177]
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
    - [0.010033, 0.18479622614746422]
    - [0.505017, -0.11239794222022192]
    - [0.986622, 0.07703947977134779]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.1517714478398026]
    - [0.511706, -0.06474867294558484]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.02400185011209348]
    - [0.280602, -0.03875092071138381]
    - [0.99, -0.01589582460792284]
swing_foot:
  height:
  - [0.0, -0.04979923408513209]
  - [0.15, 0.12545688240362812]
  - [0.4, 0.14191972679635614]
  - [0.6535000000000001, 0.034352866336742185]
  - [0.807, -0.043870831409292224]
  - [1.0, -0.0406497364135399]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
