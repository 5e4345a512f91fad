name: dry
description: "Flat dry ground, no liquid: the baseline walk."
liquid:
  height: 0.0
