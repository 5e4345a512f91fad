name: live_pool
description: "`hydrowalk live`'s pool: 300 m long, 6 m wide, walls 1.5 m high, water 0.5 m deep to start (the Water height slider sets it)."
ground:
  size: [320.0, 20.0]
  x_start: -10.0
pool:
  enabled: true
  x_range: [-3.0, 300.0]
  width: 6.0
  wall_height: 1.5
  wall_thickness: 0.1
liquid:
  height: 0.5
  density: 1000.0
  viscosity: 1.0
