name: water_0.75
description: "Water 0.75 m deep (mid-thigh) over the whole floor."
liquid:
  height: 0.75
  density: 1000.0
  viscosity: 1.0
