name: pool_short
description: "A short walled pool for the demo: dry 0-1.5 m, down to 0.5 m deep by 3.5 m, deep to 6.5 m, back to dry by 8.5 m."
pool:
  enabled: true
  x_range: [-1.5, 13.0]
  width: 3.0
  wall_height: 1.3
  wall_thickness: 0.1
liquid:
  profile: [[1.5, 0.0], [3.5, 0.5], [6.5, 0.5], [8.5, 0.0]]
  density: 1000.0
  viscosity: 1.0
