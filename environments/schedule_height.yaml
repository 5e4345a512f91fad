name: schedule_height
description: "Water rising and falling during the run: 0.25 m, 0.5 m at 5 s, 1.0 m at 10 s, back to 0.5 m at 15 s."
liquid:
  height: 0.25
  density: 1000.0
  viscosity: 1.0
  schedule:
  - {time: 5.0, height: 0.5}
  - {time: 10.0, height: 1.0}
  - {time: 15.0, height: 0.5}
