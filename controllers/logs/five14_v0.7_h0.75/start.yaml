# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/five14_v0.7_h0.50/start.yaml --speed 0.7 --water-height 0.50 --out controllers/logs/five14_v0.7_h0.50/optimized.yaml --work-dir controllers/logs/five14_v0.7_h0.50 --workers 2 --set 'cma: {seed: 1, max_generations: 40, stop_after: 3}' --set 'post_window_time: 0.5'
# Start: start.yaml; seed 1; best fitness 489866; details {"status": "ok", "motion_cost": 489866.1949542718, "penalty": 0.0, "speed_error": 0.00499437706852679, "recovery_steps": 0, "energy": 1240.814245540094, "drag": 40.458185683395534, "acc": 466867.51911929704, "window_start": 5.5200000000000005, "max_swing_foot_height": 0.18350481996268772}
# Variant of the diagram's standard controller: lists only what differs.
name: optimized
description: optimized for 0.7 m/s in 0.5 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
speed: 0.7
water_height: 0.5
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, 0.0010076681297654794]
    - [0.538462, 0.09678396214548646]
    - [0.966555, 0.00597038218249657]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.04238110812931589]
    - [0.491639, 0.014770126140381229]
    - [0.993311, 0.2020610883120985]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4736646060583261]
    - [0.207358, 0.21589023153897915]
    - [0.662207, -0.012135744662860867]
    - [1.0, -0.008346467319232866]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5775100408955676]
    - [0.22408, 0.8776536775399855]
    - [0.431438, -0.18694635374827373]
    - [0.688963, -0.689723667249562]
    - [0.986622, -0.7031874049646986]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.10250815590620396]
    - [0.551839, -0.1669638484814179]
    - [1.0, 0.07524923269264477]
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
    - [0.010033, -0.12290730715927273]
    - [0.505017, -0.16474455147707698]
    - [0.986622, -0.12148917125558896]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.10623441471043858]
    - [0.511706, 0.04293551076621867]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.07211774477323758]
    - [0.280602, 0.18999479087009338]
    - [0.99, 0.16689977198117578]
swing_foot:
  height:
  - [0.0, 0.05298175278564161]
  - [0.15, 0.2520994833753371]
  - [0.4, 0.13329156303030243]
  - [0.65, 0.18023779977647308]
  - [0.85, -0.0499375168270616]
  - [1.0, -0.03473665658796054]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
