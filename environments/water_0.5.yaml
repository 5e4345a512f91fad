name: water_0.5
description: "Water 0.5 m deep (just above the knees) over the whole floor."
liquid:
  height: 0.5
  density: 1000.0
  viscosity: 1.0
