# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/five14_v0.7_h0.25/start.yaml --speed 0.7 --water-height 0.25 --out controllers/logs/five14_v0.7_h0.25/optimized.yaml --work-dir controllers/logs/five14_v0.7_h0.25 --workers 2 --set 'cma: {seed: 1, max_generations: 40, stop_after: 3}' --set 'post_window_time: 0.5'
# Start: start.yaml; seed 1; best fitness 1.01103e+10; details {"status": "ok", "motion_cost": 435932.78600635036, "penalty": 10109909406.738028, "speed_error": 0.007693658471661924, "recovery_steps": 0, "energy": 1018.4576376608475, "drag": 12.426892169193, "acc": 412088.13687193906, "window_start": 5.3, "max_swing_foot_height": 0.17901323308814257}
# Variant of the diagram's standard controller: lists only what differs.
name: optimized
description: optimized for 0.7 m/s in 0.25 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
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
    - [0.020067, 0.05375978403653636]
    - [0.538462, 0.12400174429238398]
    - [0.966555, 0.10901990168313351]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.0871349283390703]
    - [0.491639, -0.03218564929819538]
    - [0.993311, 0.1351832891551053]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.38893933612358456]
    - [0.207358, 0.18818518426291275]
    - [0.662207, -0.04292875870184741]
    - [1.0, -0.04159080893249956]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.635529807504347]
    - [0.22408, 0.8749170662964704]
    - [0.431438, -0.12412302261213545]
    - [0.688963, -0.706848068590046]
    - [0.986622, -0.7339732868586095]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.14191997284226437]
    - [0.551839, -0.235673362581795]
    - [1.0, 0.012019182135725441]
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
    - [0.010033, -0.0720622339133386]
    - [0.505017, -0.16880334555040233]
    - [0.986622, -0.05803407991258565]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.06464737044708242]
    - [0.511706, -0.01195260392621559]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.07309408683240719]
    - [0.280602, 0.1493819641556914]
    - [0.99, 0.12773610425453835]
swing_foot:
  height:
  - [0.0, 0.052853442597043984]
  - [0.15, 0.14030990782220468]
  - [0.4, 0.18669765668941007]
  - [0.65, 0.11304036431633932]
  - [0.85, -0.04242157916158216]
  - [1.0, -0.01661197674415866]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
