# SIMBICON walk (Coros et al. 2009 gains and trajectories): reference trajectories,
# constant-gain PD with SIMBICON root control, torque limits. No foot placement,
# gravity compensation or speed control: the baseline the Coros 2010 blocks add to.
base: coros2010
name: coros2010_simbicon
description: SIMBICON walk from a mid-stride start (reference trajectories + PD + torque limits).
blocks:
  combiner: null
  foot_placement: null
  swing_ik: null
  compensator: null
  velocity_controller: null
  liquid: null
