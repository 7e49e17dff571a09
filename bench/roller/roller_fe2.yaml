# The FE2 roller's first deck (issue 16; docs/roller.md, "The FE2 roller"): not a working
# study yet. A towed drum (R = 0.6 m, 25 kN/m, Coulomb friction 0.5) set down at
# x = 0.06 m on a 0.3 m x 50 mm layer of 30 x 4 cells (480 Gauss points), each a periodic
# DEM RVE of inputs/rve/sample_roller.yaml at 100 particles - the thesis material
# precompacted to 6e5 Pa and unloaded, jammed at no stress, so the layer has a free surface
# at rest - and rolled 2 passes between 0.06 and 0.24 m. Contact penalty 0.005 x the
# material's stiffness scale: the calibrated Cam Clay on this deck
# (--set 'material={include: ../../data/calibrated/thesis_material_probed_camclay.yaml,
# set: [initial_yield_pressure=6.0e5]}') sets down at 0.005, and not at 0.05. Measured on
# 1 thread beside other jobs: t = 0 in 1 Newton iteration; the first load step (a tenth of
# the line load) converges linearly at about 50 s an iteration (1202 -> 223 N in 3, 28 N
# in 13) and then stalls (27.6 N at 14). It was stopped there.
#
# run: fe2dem macro bench/roller/roller_fe2.yaml --out out/roller_fe2
title: FE2 roller - two passes over a layer of unstressed DEM RVEs
mesh:
  layer: {dim: 2, cells: [30, 4], lower: [0, 0], upper: [0.3, 0.05], grading: 0.5}
material:
  model: dem_rve
  deck: ../../inputs/rve/sample_roller.yaml
  set: ["sample.generate.count=100", "boundary.periodic.box=[0.05,0.05,0.05]"]
boundary:
  - {name: base, where: {y: min}, displacement: {x: 0, y: 0}}
  - {name: ends, where: {x: both}, displacement: {x: 0}}
drum:
  radius: 0.6
  path: {from: 0.06, to: 0.24, passes: 2, speed: 1.0, start: 0.05}
  line_load: 25.0e3
  friction: 0.5
  rotation: towed
  penalty: 0.005
steps: {end_time: 0.41, dt: 0.005, max_iterations: 50, output_interval: 0.05}
initial_volume_fraction: 0.5966
