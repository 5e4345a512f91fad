name: schedule_viscosity
description: "Water 0.5 m deep that turns 3x more viscous at 10 s."
liquid:
  height: 0.5
  density: 1000.0
  viscosity: 1.0
  schedule:
  - {time: 10.0, viscosity: 3.0}
