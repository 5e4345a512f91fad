# Three bodies from one SDFormat file (models/hulls.sdf) in 3 m of water, their volumes read from the
# SceneGraph: a box barge (its hull a triangle mesh) released 5 cm high and heeled 10 degrees, which
# settles at its Archimedes draft and rolls back upright; a tall column heeled 5 degrees, whose metacentre
# lies below its centre of mass, which capsizes; and a dense block that sinks flat at its terminal velocity.
name: floating_hulls
description: "a barge rights itself at its draft, a column capsizes, a block sinks at terminal velocity"
models: [models/hulls.sdf]
starts:
  barge: {position: [0.0, 0.0, 3.15], rpy: [0.17453292519943295, 0.0, 0.0]}
  column: {position: [0.0, 3.0, 2.6], rpy: [0.08726646259971647, 0.0, 0.0]}
  sinker: {position: [0.0, -3.0, 2.7]}
liquid: {height: 3.0, density: 1000.0, viscosity: 1.0}
liquid_forces: {geometry: proximity, element_size: 0.05}
ground: true
duration: 6.0
time_step: 0.001
sample_period: 0.01
