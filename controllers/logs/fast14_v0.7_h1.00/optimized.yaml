# Optimized by: hydrowalk optimize paper_optimize --start controllers/logs/fast14_v0.7_h1.00/start.yaml --speed 0.7 --water-height 1.0 --config controllers/logs/fast14_v0.7_h1.00/config.yaml --out controllers/logs/fast14_v0.7_h1.00/optimized.yaml --work-dir controllers/logs/fast14_v0.7_h1.00 --workers 2 --resume --set 'cma: {stop_after: 3}'
# Start: start.yaml; seed 1; best fitness 1.21844e+10; details {"status": "ok", "motion_cost": 296658.1504993583, "penalty": 0.0, "speed_error": 0.006143198553740903, "recovery_steps": 0, "energy": 990.9027714028349, "drag": 110.03692810582889, "acc": 288366.88200135634, "window_start": 5.01, "max_swing_foot_height": 0.1815387293187602, "extra": [{"speed": 0.8, "fitness": 12184121186.818287, "status": "ok", "speed_error": 0.17452659981219254}]}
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
    - [0.020067, -0.09478421534551622]
    - [0.538462, 0.07754350459379558]
    - [0.966555, -0.021397843864626374]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.020197378758260796]
    - [0.491639, 0.04491332488952961]
    - [0.993311, 0.050601429319678724]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.2657148467088439]
    - [0.207358, 0.28529056512948076]
    - [0.662207, 0.037763729608967435]
    - [1.0, 0.0792807882195264]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.4167150212612272]
    - [0.22408, 0.8956372598455841]
    - [0.431438, -0.0036878619694768536]
    - [0.688963, -0.8999244198773266]
    - [0.986622, -0.8779090230557886]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.052068765776681084]
    - [0.551839, -0.02001186074454847]
    - [1.0, 0.13744220558755763]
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
    - [0.010033, 0.19482115824537544]
    - [0.505017, -0.07861424949375546]
    - [0.986622, 0.09015373851364633]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, -0.2057527861382164]
    - [0.511706, -0.01906228054597224]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.06078478635487526]
    - [0.280602, 0.07756148431948029]
    - [0.99, -0.04478964604196208]
swing_foot:
  height:
  - [0.0, -0.016142739722745096]
  - [0.15, 0.19866947952147443]
  - [0.4, 0.13362778660302882]
  - [0.6535000000000001, 0.044949369720004725]
  - [0.807, -0.033856032302471556]
  - [1.0, -0.04961934968977238]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.052]
  - [0.3, 0.594]
  - [0.5, 0.982]
  - [0.7, 1.0]
  - [1.0, 1.0]
