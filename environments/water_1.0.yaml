name: water_1.0
description: "Water 1.0 m deep (about hip level) over the whole floor."
liquid:
  height: 1.0
  density: 1000.0
  viscosity: 1.0
