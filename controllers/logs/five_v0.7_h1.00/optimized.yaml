# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/five_v0.7_h1.00/start.yaml --speed 0.7 --water-height 1.00 --out controllers/logs/five_v0.7_h1.00/optimized.yaml --work-dir controllers/logs/five_v0.7_h1.00 --workers 2 --resume --set 'cma: {seed: 1, max_generations: 40, stop_after: 3}'
# Start: start.yaml; seed 1; best fitness 1.18914e+10; details {"status": "ok", "motion_cost": 898787.7114370061, "penalty": 11890536452.906649, "speed_error": 0.1323375517034654, "recovery_steps": 0, "energy": 1059.5930537072823, "drag": 97.54057168351926, "acc": 820910.8992184547, "window_start": 5.53, "max_swing_foot_height": 0.2873642100720498}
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
    - [0.020067, 0.04924549514112943]
    - [0.538462, 0.055924484188816806]
    - [0.966555, -0.09246597102031129]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.10853118186352405]
    - [0.491639, 0.012457521408788957]
    - [0.993311, 0.11263545107853254]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.5429646285801065]
    - [0.207358, 0.3156925583415426]
    - [0.662207, 0.1269451481717317]
    - [1.0, 0.036044083877307155]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.581088744856515]
    - [0.22408, 0.97801968332909]
    - [0.431438, -0.21254122371856496]
    - [0.688963, -0.5129234222885011]
    - [0.986622, -0.7166227126739713]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.024301718884648577]
    - [0.551839, -0.1781389024529848]
    - [1.0, 0.029023226621219183]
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
    - [0.010033, 0.014261756736062288]
    - [0.505017, -0.1786012083017551]
    - [0.986622, -0.1902291563871189]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.11487918904833519]
    - [0.511706, -0.03910608130971562]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.004907912563405708]
    - [0.280602, 0.1370489304109509]
    - [0.99, 0.1511639405616617]
swing_foot:
  height:
  - [0.0, 0.05771463230298381]
  - [0.15, 0.3737927117813474]
  - [0.4, 0.2720317049834829]
  - [0.65, 0.15331923370616748]
  - [0.85, -0.04998647572706885]
  - [1.0, -0.032047109731595066]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
