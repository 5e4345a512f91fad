name: schedule_liquid
description: "Water 0.5 m deep that turns 1.5x denser at 5 s and 3x more viscous at 10 s."
liquid:
  height: 0.5
  density: 1000.0
  viscosity: 1.0
  schedule:
  - {time: 5.0, density: 1500.0}
  - {time: 10.0, viscosity: 3.0}
