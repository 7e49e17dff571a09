# FE2 in the thesis's mold (the path of inputs/thesis/camclay_one_element.yaml: sides
# confined, bottom fixed, the top down to eps = 0.2 and back up as a platen that lets go):
# every Gauss point owns a periodic DEM RVE of the thesis's material (k1 = 30e5 N/m,
# radii uniform in [1, 4.5] mm, Table 6 otherwise: inputs/rve/sample.yaml with the
# overrides below) prepared by pressure control to the mold sample's p_ref = 6e3 Pa
# (0.06 in thesis units). At that pressure the periodic packing does not jam: the sample
# starts at nu = 0.497 with p ~ 0 (docs/compare.md). 100 particles per RVE (the RVE-size
# caveats of docs/fe2.md apply); the study inputs/compare/thesis_mold.yaml compares it
# with the DEM and Cam Clay.
#
# run: fe2dem macro inputs/thesis/fe2_one_element_mold.yaml --out out/fe2_mold
# test: --set steps.end_time=0.1
title: FE2 one-element uniaxial compaction in a mold, the thesis's material
mesh:
  box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}
material:
  model: dem_rve
  deck: ../rve/sample.yaml
  set: ["species.particle.normal.k1=30", "sample.generate.radius={uniform: [0.001, 0.0045]}",
        "sample.generate.count=100", "boundary.periodic.box=[0.05,0.05,0.05]",
        "stages[1].cell.pressure=0.06", "stages[2].cell.pressure=0.06"]
  inertial_number: 1.0e-2
  hold: {criterion: stress_window, tolerance: 3.0e-4, window: 200, max_steps: 20000, relaxation: fire, fire: {dt_max: 4}}
  tangent: condensed
boundary:
  - {name: bottom, where: {z: min}, displacement: {z: 0}}
  - {name: side_x, where: {x: both}, displacement: {x: 0}}
  - {name: side_y, where: {y: both}, displacement: {y: 0}}
  - name: top
    where: {z: max}
    displacement: {z: {table: [[0, 0], [1, -0.02], [2, 0]]}}
    unilateral: true
steps: {end_time: 2, dt: 0.05, dt_max: 0.05}
initial_volume_fraction: 0.497
