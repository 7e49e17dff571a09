# Plane-strain compaction of a 0.08 m asphalt layer (Cam Clay, Table 7 hardening, M = 0.6)
# between rigid frictionless end walls, on a mesh graded towards the top surface (top cells
# a quarter of the bottom ones' thickness), by a rough platen that tilts as it goes down
# (u = s(t) G X: 10 % of the thickness at x = 0, 15 % at x = 0.3 m). The density
# (volume_fraction) grows towards x = 0.3 m and under the platen. Fields in ParaView.
#
# run: fe2dem macro inputs/examples/macro_plane_strain_layer.yaml --out out/macro_layer
# expect: steps.accepted = 13 +- 0
# expect: peak_compressive_stress_Pa = 3494245.648 +- 0.0001%
# expect: final.p_Pa = 3236300.975 +- 0.0001%
title: Plane-strain layer compacted by a tilting platen
mesh:
  layer: {dim: 2, cells: [24, 8], lower: [0, 0], upper: [0.3, 0.08], grading: 0.25}
material:
  model: cam_clay
  E: 1.0e9
  nu: 0.3
  M: 0.6
  initial_plastic_strain: 1.0e-5
  hardening:
    measures: engineering_cauchy
    file: ../../data/thesis/table7_camclay_hardening.csv  # Table 7: eps_vol_pl, p_c_Pa
boundary:
  - {name: base, where: {y: min}, displacement: {y: 0}}
  - {name: ends, where: {x: both}, displacement: {x: 0}}
  - name: platen
    where: {y: max}
    displacement:
      gradient: [[0, 0, 0], [-0.13333, -1.0, 0], [0, 0, 0]]
      scale: {table: [[0, 0], [1, 0.1]]}
steps: {end_time: 1, dt: 0.05, dt_max: 0.1, output_interval: 0.25}
initial_volume_fraction: 0.5
