# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/blend_v0.7_h0.00/start.yaml --speed 0.7 --water-height 0.0 --config controllers/logs/blend_v0.7_h0.00/config.yaml --out controllers/logs/blend_v0.7_h0.00/optimized.yaml --work-dir controllers/logs/blend_v0.7_h0.00 --workers 1
# Start: start.yaml; seed 1; best fitness 1.01085e+10; details {"status": "ok", "motion_cost": 369772.11583075434, "penalty": 0.0, "speed_error": 0.0002720546857818418, "recovery_steps": 0, "energy": 880.1428168252039, "drag": 0.0, "acc": 365512.9589630105, "window_start": 5.44, "max_swing_foot_height": 0.09995430333356206, "blend": [{"speed": 0.45, "fitness": 225679.337041054, "status": "ok", "speed_error": 0.0032595072983804263}, {"speed": 0.6, "fitness": 10107952323.392006, "status": "ok", "speed_error": 0.006458757077099753}]}
# Variant of the diagram's standard controller: lists only what differs.
name: optimized
description: optimized for 0.7 m/s in 0.0 m of water (eq. 2, weights default)
source: hydrowalk optimize (CMA-ES, eq. 2) from start.yaml
speed: 0.7
water_height: 0.0
trajectories:
- joint: root
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.020067, 0.03240705866862936]
    - [0.538462, 0.1270921425713631]
    - [0.966555, 0.08681366286930908]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.06729088165162295]
    - [0.491639, -0.042056362933053044]
    - [0.993311, 0.11517469894990451]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.37748958994434667]
    - [0.207358, 0.09714210899433928]
    - [0.662207, 0.09157048927399576]
    - [1.0, 0.0026705143937620075]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.556441770716288]
    - [0.22408, 0.8802996588689022]
    - [0.431438, -0.04783074758921373]
    - [0.688963, -0.7323175497638077]
    - [0.986622, -0.7221078618088358]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.1478196023824036]
    - [0.551839, -0.17522387100285855]
    - [1.0, 0.02510750247242242]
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
    - [0.010033, 0.05768663167130908]
    - [0.505017, -0.10280820273629487]
    - [0.986622, 0.022174892502939865]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.050623039317316314]
    - [0.511706, 0.06489760823842267]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.08949095018354752]
    - [0.280602, 0.03843904697540427]
    - [0.99, -0.08420628853731439]
swing_foot:
  height:
  - [0.0, -0.04118456140495005]
  - [0.15, 0.1375081888757303]
  - [0.4, 0.08343511680558172]
  - [0.65, 0.06932783302924683]
  - [0.85, -0.03351171966259288]
  - [1.0, 0.013292048455788047]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
