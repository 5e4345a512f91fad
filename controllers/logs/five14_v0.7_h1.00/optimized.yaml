# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/five14_v0.7_h1.00/start.yaml --speed 0.7 --water-height 1.00 --out controllers/logs/five14_v0.7_h1.00/optimized.yaml --work-dir controllers/logs/five14_v0.7_h1.00 --workers 2 --set 'cma: {seed: 1, max_generations: 40, stop_after: 3}' --set 'post_window_time: 0.5'
# Start: start.yaml; seed 1; best fitness 1.06496e+10; details {"status": "ok", "motion_cost": 778210.9298321604, "penalty": 10648819131.087904, "speed_error": 0.045417339176153204, "recovery_steps": 0, "energy": 1183.895386912911, "drag": 118.62088382098402, "acc": 731496.9227019212, "window_start": 5.59, "max_swing_foot_height": 0.25069841860124986}
# Variant of the diagram's standard controller: lists only what differs.
name: optimized
description: optimized for 0.7 m/s in 1.0 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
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
    - [0.020067, -0.10363997122400172]
    - [0.538462, 0.08068706914303148]
    - [0.966555, -0.011608865236597397]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.012959544516155906]
    - [0.491639, 0.06587883276683305]
    - [0.993311, 0.19460314060794986]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.537815194993474]
    - [0.207358, 0.26482320670614057]
    - [0.662207, -0.03466186122884715]
    - [1.0, 0.010769704879473914]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.527261709249578]
    - [0.22408, 0.9211778595925175]
    - [0.431438, -0.24923321037532992]
    - [0.688963, -0.6510132708862634]
    - [0.986622, -0.7179171767072863]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.048239647375905366]
    - [0.551839, -0.1947978714284596]
    - [1.0, 0.09818357861341337]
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
    - [0.010033, -0.07284600092156131]
    - [0.505017, -0.16395849561685746]
    - [0.986622, -0.19057914470300794]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.04396813126706783]
    - [0.511706, 0.18578566704723598]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.04074386791264743]
    - [0.280602, 0.20435445546008674]
    - [0.99, 0.13314944928745703]
swing_foot:
  height:
  - [0.0, 0.006461696138437059]
  - [0.15, 0.2993144500774174]
  - [0.4, 0.230151704265595]
  - [0.65, 0.14331020653933058]
  - [0.85, -0.0223817698506458]
  - [1.0, -0.044423005481493756]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
