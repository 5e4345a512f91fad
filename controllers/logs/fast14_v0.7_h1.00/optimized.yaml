# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/fast14_v0.7_h1.00/start.yaml --speed 0.7 --water-height 1.0 --config controllers/logs/fast14_v0.7_h1.00/config.yaml --out controllers/logs/fast14_v0.7_h1.00/optimized.yaml --work-dir controllers/logs/fast14_v0.7_h1.00 --workers 2 --resume --set 'cma: {stop_after: 3}'
# Start: start.yaml; seed 1; best fitness 2.15525e+10; details {"status": "ok", "motion_cost": 400887.70799758047, "penalty": 10492513206.851566, "speed_error": 0.034475924479609676, "recovery_steps": 0, "energy": 994.1079943218635, "drag": 104.86413357707944, "acc": 381351.7675511497, "window_start": 4.96, "max_swing_foot_height": 0.2423512244104957, "extra": [{"speed": 0.8, "fitness": 11059629008.664965, "status": "ok", "speed_error": 0.08471066526707305}]}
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
    - [0.020067, -0.13134279793067594]
    - [0.538462, 0.07238797307559253]
    - [0.966555, -0.03709250044244732]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.007277013295707104]
    - [0.491639, 0.0624548496537344]
    - [0.993311, 0.040674375087810744]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.34675776248368595]
    - [0.207358, 0.3275817273171324]
    - [0.662207, 0.10400455304943625]
    - [1.0, 0.08940438617910755]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.398005699306683]
    - [0.22408, 0.9253171077803606]
    - [0.431438, -0.03984149398744427]
    - [0.688963, -0.9150109754858318]
    - [0.986622, -0.9175142585075827]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, 0.04336073948868567]
    - [0.551839, -0.062465069060625225]
    - [1.0, 0.13561204038603025]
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
    - [0.010033, 0.255114860280209]
    - [0.505017, -0.05804752229296676]
    - [0.986622, 0.04085456310298749]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.18102940308246288]
    - [0.511706, -0.09813997031029331]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.08983034292389856]
    - [0.280602, -0.037308619543903215]
    - [0.99, -0.08013656101746178]
swing_foot:
  height:
  - [0.0, -0.03795996424517834]
  - [0.15, 0.2570716337331629]
  - [0.4, 0.2245218946572204]
  - [0.6535000000000001, 0.05467140975822742]
  - [0.807, -0.04041871361835489]
  - [1.0, -0.04999918822421933]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
