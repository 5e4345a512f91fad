# The Bip standing in 0.5 m of water for 10 s under joint PD, buoyancy and drag acting on it
name: stand_in_water
description: Stand in 0.5 m of water under joint PD, with the liquid's buoyancy and drag.
environment: water_0.5
duration: 10.0
target: {sagittal_speed: 0.0}
blocks:
  controller: !StandingPd {}
  liquid: !LiquidForces {}
