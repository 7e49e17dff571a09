# A rigid drum (R = 0.6 m, 25 kN/m) pressed on a thick elastic layer (E = 1 GPa, nu = 0.3):
# Hertz's line contact on a half-space gives the contact half-width b = sqrt(4 P R / (pi E*))
# = 4.169 mm and the peak pressure p0 = 2 P / (pi b) = 3.818 MPa, E* = E / (1 - nu^2). The
# layer is 12 b deep and 24 b wide, the mesh 5 nodes across the contact (h = b / 2.5), and
# the contact's normal penalty is augmented until the nodal forces settle to 1e-3
# (tests/macro/fe/test_drum.cpp checks b and p0 within 2 % at two mesh sizes).
#
# run: fe2dem macro inputs/examples/drum_hertz.yaml --out out/drum_hertz
# expect: final.drum.force_N_per_m[1] = 25000 +- 0.0001%
# expect: final.drum.peak_pressure_Pa = 3.818e6 +- 2%
title: Hertz line contact of a rigid drum on an elastic layer
mesh:
  layer: {dim: 2, cells: [60, 12], lower: [-0.05, -0.05], upper: [0.05, 0], grading: 0.05}
material: {model: elastic, E: 1.0e9, nu: 0.3}
boundary:
  - {name: base, where: {y: min}, displacement: {x: 0, y: 0}}
  - {name: sides, where: {x: both}, displacement: {x: 0}}
drum:
  radius: 0.6
  position: 0
  line_load: {table: [[0, 0], [1, 25.0e3]]}
  augmentations: 10
steps: {end_time: 1, dt: 0.25}
