# A drained triaxial test on one Cam Clay element, the path of the DEM's triaxial test
# (inputs/thesis/triaxial.yaml, thesis section 6.3) at its highest confinement, 6e5 Pa: the
# element rests on frictionless symmetry planes (x = 0, y = 0, z = 0), its two free sides
# carry the confining stress from the first step on, and the top is pressed down at a
# constant rate to 20 % axial strain (q and p in curve.csv; axial strain = -top_uz / 0.1 m).
# The element starts consolidated at the confinement (its yield surface at p_c = 6e5 Pa, the
# plastic strain where the hardening table reaches it), as the DEM sample was prepared by
# pressure control to it. The thesis's Table 7 material with M = 0.6 (eq. 42); the comparison
# inputs/compare/drained_triaxial.yaml runs it also with the calibrated material.
#
# run: fe2dem macro inputs/thesis/camclay_one_element_triaxial.yaml --out out/camclay_triaxial
title: Cam Clay one-element drained triaxial compression at 6e5 Pa
mesh:
  box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}
material:
  model: cam_clay
  E: 1.0e9
  nu: 0.3
  M: 0.6
  beta: 1.0
  K: 1.0
  initial_yield_pressure: 6.0e5   # consolidated at the confinement, as the DEM sample was prepared
  hardening:
    measures: engineering_cauchy
    file: ../../data/thesis/table7_camclay_hardening.csv  # Table 7: eps_vol_pl, p_c_Pa
boundary:
  - {name: bottom, where: {z: min}, displacement: {z: 0}}
  - {name: sym_x, where: {x: min}, displacement: {x: 0}}
  - {name: sym_y, where: {y: min}, displacement: {y: 0}}
  - {name: side_x, where: {x: max}, traction: {x: -6.0e5}}
  - {name: side_y, where: {y: max}, traction: {y: -6.0e5}}
  - {name: top, where: {z: max}, displacement: {z: {rate: -0.01}}}
steps: {end_time: 2, dt: 0.01, dt_max: 0.01, output_interval: 0.1}
initial_volume_fraction: 0.5
