name: pool_ramp
description: "Walk into a walled pool: dry 0-3 m, ramp down to 0.5 m deep by 6 m, deep to 14 m, ramp out to dry by 17 m."
pool:
  enabled: true
  x_range: [-2.0, 22.0]
  width: 4.0
  wall_height: 1.4
  wall_thickness: 0.1
liquid:
  # The profile gives the surface height above the floor along x; beyond the end knots it stays constant.
  profile: [[3.0, 0.0], [6.0, 0.5], [14.0, 0.5], [17.0, 0.0]]
  density: 1000.0
  viscosity: 1.0
