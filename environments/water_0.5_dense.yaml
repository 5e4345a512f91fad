name: water_0.5_dense
description: "A dense liquid (1500 kg/m^3, like brine or mud) 0.5 m deep."
liquid:
  height: 0.5
  density: 1500.0
  viscosity: 1.0
