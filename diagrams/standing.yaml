# The character standing still under joint PD: the smallest runnable diagram.
name: standing
description: Stand in place with joint PD (no walking controller).
environment: dry
duration: 20.0
target: {sagittal_speed: 0.0}
blocks:
  controller: !StandingPd {}
