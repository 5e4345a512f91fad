# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/five_v0.7_h0.75/start.yaml --speed 0.7 --water-height 0.75 --out controllers/logs/five_v0.7_h0.75/optimized.yaml --work-dir controllers/logs/five_v0.7_h0.75 --workers 2 --set 'cma: {seed: 1, max_generations: 40, stop_after: 3}'
# Start: start.yaml; seed 1; best fitness 377849; details {"status": "ok", "motion_cost": 377848.5665706875, "penalty": 0.0, "speed_error": 3.7808572212472136e-05, "recovery_steps": 0, "energy": 1139.5096422937347, "drag": 100.01251073974397, "acc": 372531.79680552485, "window_start": 5.55, "max_swing_foot_height": 0.2076597751158766}
# Variant of the diagram's standard controller: lists only what differs.
name: optimized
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
    - [0.020067, 0.011419359868014916]
    - [0.538462, 0.12647392124193554]
    - [0.966555, -0.037789511623511074]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.08278544948934569]
    - [0.491639, 0.09383406838928296]
    - [0.993311, 0.0854096291731643]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.46815859575759744]
    - [0.207358, 0.24145702605486163]
    - [0.662207, 0.0021840258434476355]
    - [1.0, 0.011363874235861642]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5964684786661156]
    - [0.22408, 0.8931572021891109]
    - [0.431438, -0.2152070498367109]
    - [0.688963, -0.564112253050413]
    - [0.986622, -0.697739580909539]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.09959462778202258]
    - [0.551839, -0.21778918626071458]
    - [1.0, 0.054131290770976004]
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
    - [0.010033, -0.06337674223025444]
    - [0.505017, -0.20092221123973814]
    - [0.986622, -0.10364266661515306]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.12749049496281514]
    - [0.511706, 0.020345270852627863]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.07545373973565342]
    - [0.280602, 0.17619983905832942]
    - [0.99, 0.1374530773426165]
swing_foot:
  height:
  - [0.0, -0.018728106361431206]
  - [0.15, 0.3058054374756044]
  - [0.4, 0.17788764953298558]
  - [0.65, 0.1670226583457011]
  - [0.85, -0.04669326197995994]
  - [1.0, -0.04988079856557113]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
