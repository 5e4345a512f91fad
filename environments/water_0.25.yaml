name: water_0.25
description: "Water 0.25 m deep (mid-shin) over the whole floor."
liquid:
  height: 0.25
  density: 1000.0
  viscosity: 1.0
