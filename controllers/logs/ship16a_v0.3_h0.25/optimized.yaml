# Optimized by: hydrowalk optimize paper_optimize_shipped --start controllers/logs/ship16_v0.3_h0.25/start.yaml --speed 0.3 --water-height 0.25 --config controllers/logs/ship16_v0.3_h0.25/config.yaml --out controllers/logs/ship16_v0.3_h0.25/optimized.yaml --work-dir controllers/logs/ship16_v0.3_h0.25 --workers 2 --set 'cma: {stop_after: 8}'
# Start: start.yaml; seed 1; best fitness 3.44316e+06; details {"status": "ok", "motion_cost": 1138998.4514127183, "penalty": 0.0, "speed_error": 0.0008836585178150225, "recovery_steps": 0, "energy": 1088.2059186248546, "drag": 4.492150468772305, "acc": 638068.6524751545, "window_start": 5.53, "max_swing_foot_height": 0.19751283476470563, "extra": [{"speed": 0.2, "fitness": 1222293.738599946, "status": "ok", "speed_error": 0.0015371372925688798}], "blend": [{"speed": 0.45, "fitness": 1081865.4067475346, "status": "ok", "speed_error": 0.0011615292348125528}]}
# Variant of the diagram's standard controller: lists only what differs.
name: optimized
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
    - [0.020067, -0.21890128284109944]
    - [0.538462, 0.1834013718214817]
    - [0.966555, -0.042484719631077306]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.006689, -0.052523190946558926]
    - [0.491639, 0.026237199413272634]
    - [0.993311, 0.1514255015423826]
- joint: stance_knee
  frame: local
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.046823, 0.4698915128745126]
    - [0.207358, 0.14024699370190757]
    - [0.662207, 0.032145032177071944]
    - [1.0, -0.032638646555776155]
- joint: swing_ankle
  frame: character
  strength:
  - [0.0, 1.0]
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.0, 1.417647427955608]
    - [0.22408, 0.8708365249118435]
    - [0.431438, -0.003406067715125475]
    - [0.688963, -0.6909697211807623]
    - [0.986622, -0.7396512389459237]
- joint: stance_ankle
  frame: character
  components:
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.016722, -0.042027089514874306]
    - [0.551839, -0.11556889863174022]
    - [1.0, 0.10236566872064241]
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
    - [0.010033, 0.05373159990156824]
    - [0.505017, -0.2304924782250795]
    - [0.986622, -0.03408244857134718]
  - axis: [0.0, 1.0, 0.0]
    knots:
    - [0.117057, 0.08605209685948283]
    - [0.511706, -0.07115708450867342]
  - axis: [1.0, 0.0, 0.0]
    knots:
    - [0.0, 0.015196017972552052]
    - [0.280602, 0.1030870390598146]
    - [0.99, -0.024434727909802233]
swing_foot:
  height:
  - [0.0, 0.10935589709554379]
  - [0.15, 0.2401468727635459]
  - [0.4, 0.1959351522553833]
  - [0.6880000000000001, 0.07906957402453177]
  - [0.876, -0.0020559859927901103]
  - [1.0, 0.04353491243857841]
  horizontal:
  - [0.0, 0.0]
  - [0.1, 0.133]
  - [0.3, 0.826]
  - [0.5, 0.967]
  - [0.7, 1.0]
  - [1.0, 1.0]
