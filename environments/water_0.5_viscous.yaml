name: water_0.5_viscous
description: "A viscous liquid (drag factor mu = 3) 0.5 m deep."
liquid:
  height: 0.5
  density: 1000.0
  viscosity: 3.0
