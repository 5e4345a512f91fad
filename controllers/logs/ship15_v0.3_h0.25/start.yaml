# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/blend_v0.3_h0.25/start.yaml --speed 0.3 --water-height 0.25 --config controllers/logs/blend_v0.3_h0.25/config.yaml --out controllers/logs/blend_v0.3_h0.25/optimized.yaml --work-dir controllers/logs/blend_v0.3_h0.25 --workers 1
# Start: start.yaml; seed 1; best fitness 1.59719e+06; details {"status": "ok", "motion_cost": 663419.1235853352, "penalty": 0.0, "speed_error": 5.478332779140782e-06, "recovery_steps": 0, "energy": 928.8966851768616, "drag": 3.824302813957227, "acc": 627297.2771059544, "window_start": 6.17, "max_swing_foot_height": 0.20029770098577865, "blend": [{"speed": 0.45, "fitness": 594145.5057907597, "status": "ok", "speed_error": 0.002274638601617862}, {"speed": 0.6, "fitness": 339628.17136211, "status": "ok", "speed_error": 0.0030366750415528054}]}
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
    - [0.020067, -0.0829692508136554]
    - [0.538462, 0.01992420785554208]
    - [0.966555, -0.025839132168233137]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.021953045524276443]
    - [0.491639, -0.03973822835593375]
    - [0.993311, 0.04792671793342662]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.5122570559017899]
    - [0.207358, 0.14695108822693842]
    - [0.662207, -0.060159588754454735]
    - [1.0, -0.010969807895148813]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.4666451328017818]
    - [0.22408, 0.8658551739035848]
    - [0.431438, -0.0358731418946106]
    - [0.688963, -0.6446592586082236]
    - [0.986622, -0.7924424702934765]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.1194474644222563]
    - [0.551839, -0.22398252472077987]
    - [1.0, 0.04748570994544752]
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
    - [0.010033, -0.014968367741419079]
    - [0.505017, -0.11319714277279479]
    - [0.986622, 0.029240267555014736]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.03327573213557407]
    - [0.511706, -0.025514522689314294]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.03169751693907871]
    - [0.280602, 0.09232830322638688]
    - [0.99, 0.01683804416708843]
swing_foot:
  height:
  - [0.0, 0.08035621026316184]
  - [0.15, 0.23993797362074187]
  - [0.4, 0.2190800234394502]
  - [0.6880000000000001, 0.1272273087053142]
  - [0.876, 0.020756353411845917]
  - [1.0, 0.01114664139265216]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.133]
  - [0.3, 0.826]
  - [0.5, 0.967]
  - [0.7, 1.0]
  - [1.0, 1.0]
