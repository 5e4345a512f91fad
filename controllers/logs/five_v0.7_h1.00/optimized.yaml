# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/five_v0.7_h1.00/start.yaml --speed 0.7 --water-height 1.00 --out controllers/logs/five_v0.7_h1.00/optimized.yaml --work-dir controllers/logs/five_v0.7_h1.00 --workers 2 --set 'cma: {seed: 1, max_generations: 40, stop_after: 3}'
# Start: start.yaml; seed 1; best fitness 1.24647e+16; details {"status": "diverged", "fall_time": 12.81}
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
    - [0.020067, -0.014435363027996482]
    - [0.538462, 0.07662250196664064]
    - [0.966555, -0.025349514679192837]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, 0.06795332234536951]
    - [0.491639, 0.11859478934220333]
    - [0.993311, 0.07667440294235091]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.5174758174954461]
    - [0.207358, 0.25213383789862465]
    - [0.662207, 0.11172038148782236]
    - [1.0, -0.08345550529684226]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.5641221388457591]
    - [0.22408, 0.9382323214935017]
    - [0.431438, -0.08878839416881915]
    - [0.688963, -0.5765442444584468]
    - [0.986622, -0.6955560834871358]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.11091060512281375]
    - [0.551839, -0.15121466628914004]
    - [1.0, 0.03976551601135097]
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
    - [0.010033, -0.0293722938746881]
    - [0.505017, -0.21691276589721653]
    - [0.986622, -0.16727259278157652]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.14316839540865534]
    - [0.511706, 0.04550537638815702]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, -0.010790121802026986]
    - [0.280602, 0.17067728064540613]
    - [0.99, 0.10658376834816696]
swing_foot:
  height:
  - [0.0, 0.007223828123721923]
  - [0.15, 0.3178427999030066]
  - [0.4, 0.1919215173574042]
  - [0.65, 0.16336685750861482]
  - [0.85, -0.014941137202608833]
  - [1.0, -0.047271976591172604]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.15]
  - [0.35, 0.7]
  - [0.6, 1.0]
  - [1.0, 1.0]
