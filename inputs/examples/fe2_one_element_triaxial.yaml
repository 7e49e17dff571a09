# FE2 drained triaxial compression of one element (docs/fe2.md): every Gauss point owns a
# periodic DEM RVE prepared by inputs/rve/sample.yaml (500 particles, jammed at p = 4e5 Pa).
# The element rests on frictionless symmetry planes (x = 0, y = 0, z = 0); the two free
# sides carry a constant confining stress equal to the sample's pressure and the top is
# compressed at a constant rate to 1 % axial strain, so that the lateral displacements are
# unknowns Newton solves for with the RVEs' tangent (newton.csv: the residual history of
# every step). The test line uses the 100-particle sample (p ~ 8e5 Pa, confined at 7e5).
#
# run: fe2dem macro inputs/examples/fe2_one_element_triaxial.yaml --out out/fe2_triaxial
# test: --set 'material.set=["sample.generate.count=100","boundary.periodic.box=[0.032,0.032,0.032]"]' --set boundary[3].traction.x=-7e5 --set boundary[4].traction.y=-7e5 --set steps.end_time=0.025
# expect: steps.accepted = 1 +- 0
# expect: peak_compressive_stress_Pa = 1038683.344 +- 0.0001%
# expect: final.p_Pa = 814025.7527 +- 0.0001%
title: FE2 one-element triaxial compression
mesh:
  box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}
material:
  model: dem_rve
  deck: ../rve/sample.yaml
  inertial_number: 1.0e-2
  hold: {criterion: stress_window, tolerance: 3.0e-4, window: 200, max_steps: 20000, relaxation: fire, fire: {dt_max: 4}}
  tangent: condensed
boundary:
  - {name: bottom, where: {z: min}, displacement: {z: 0}}
  - {name: sym_x, where: {x: min}, displacement: {x: 0}}
  - {name: sym_y, where: {y: min}, displacement: {y: 0}}
  - {name: side_x, where: {x: max}, traction: {x: -4.0e5}}
  - {name: side_y, where: {y: max}, traction: {y: -4.0e5}}
  - {name: top, where: {z: max}, displacement: {z: {rate: -0.01}}}
steps: {end_time: 1, dt: 0.025, dt_max: 0.05}
initial_volume_fraction: 0.554
