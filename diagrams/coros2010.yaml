# The Coros et al. 2010 walking controller: SIMBICON-style character-frame pose
# tracking with constant-gain PD and torque limits, inverted-pendulum foot placement
# driving swing-leg IK, gravity compensation and virtual-force speed control.
# It is paper.yaml with four blocks swapped for the Coros 2010 ones, the paper's constant-gain
# stance knee, none of paper.yaml's PD extensions (the yaw hand-over to the swing hip, the stance
# foot's yaw damping, the stance knee's rise damping) and the 0.7 m/s start its dry results were
# measured with: the ablation in one file (docs/CONTROL.md).
base: paper
name: coros2010
description: Coros 2010 controller (IPM foot placement, swing IK, gravity compensation, virtual force) on dry ground.
environment: dry
start: {at_target_speed: false, approach_speed: null}
blocks:
  combiner: !SingleReference {}
  foot_placement: !LinearIpm {alpha: 0.15, alpha_coronal: 0.12}
  pd: !PdTracking {stance_knee_weight_exponent: 0.0, stance_knee_full_weight_share: 1.0, yaw_excess_to_swing_hip: false, stance_foot_yaw_damping: 0.0, stance_knee_rise_damping: 0.0}
  compensator: !GravityCompensator {}
  velocity_controller: !VirtualForce {}
