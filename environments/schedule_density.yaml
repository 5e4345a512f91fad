name: schedule_density
description: "Water 0.5 m deep that turns 1.5x denser at 10 s."
liquid:
  height: 0.5
  density: 1000.0
  viscosity: 1.0
  schedule:
  - {time: 10.0, density: 1500.0}
