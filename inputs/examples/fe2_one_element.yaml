# FE2 uniaxial compaction of one element (docs/fe2.md): every Gauss point owns a periodic
# DEM RVE prepared by inputs/rve/sample.yaml (500 particles, Table 6 parameters, jammed
# at nu = 0.572, p = 3.9e5 Pa); the element is compacted in a frictionless rigid mold to
# eps_vol = 0.2 in 20 load steps, as the DEM uniaxial compaction of the thesis (chapter 5),
# with the consistent tangent of the RVEs' contact networks (condensed). 2 min on one
# core with the previous hold (stress window 1e-4, no relaxation, I = 1e-3; bench/fe2:
# final sigma_zz = -49 MPa at nu = 0.715).
#
# run: fe2dem macro inputs/examples/fe2_one_element.yaml --out out/fe2_one_element
# test: --set 'material.set=["sample.generate.count=100","boundary.periodic.box=[0.032,0.032,0.032]"]' --set steps.end_time=0.1
# expect: steps.accepted = 2 +- 0
# expect: peak_compressive_stress_Pa = 2244586.404 +- 0.0001%
# expect: final.p_Pa = 1706094.979 +- 0.0001%
title: FE2 one-element uniaxial compaction
mesh:
  box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}
material:
  model: dem_rve
  deck: ../rve/sample.yaml     # prepared when no `sample:` (a final.h5) is given
  inertial_number: 1.0e-2
  hold: {criterion: stress_window, tolerance: 3.0e-4, window: 200, max_steps: 20000, relaxation: fire, fire: {dt_max: 4}}
  tangent: condensed
boundary:
  - {name: bottom, where: {z: min}, displacement: {z: 0}}
  - {name: side_x, where: {x: both}, displacement: {x: 0}}
  - {name: side_y, where: {y: both}, displacement: {y: 0}}
  - {name: top, where: {z: max}, displacement: {z: {rate: -0.02}}}
steps: {end_time: 1, dt: 0.05, dt_max: 0.05}
initial_volume_fraction: 0.572
