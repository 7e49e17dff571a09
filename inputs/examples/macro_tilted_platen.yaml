# Compaction of asphalt mix (Cam Clay with the thesis's Table 7 hardening, M = 0.6) in a
# rigid, frictionless 0.1 m mold by a rough platen that tilts as it goes down: the top
# moves by u = s(t) G X, from 10 % of the height at x = 0 to 20 % at x = 0.1 m. The
# compaction is not homogeneous: density (volume_fraction, from an initial 0.5), pressure
# and plastic volumetric strain grow towards x = 0.1 m, and the platen's drag shears the
# top. Fields open in ParaView (fields.xmf); the same run on 2 ranks gives the same curves.
#
# run: fe2dem macro inputs/examples/macro_tilted_platen.yaml --out out/macro_tilted
# run (2 ranks): mpirun -np 2 fe2dem macro inputs/examples/macro_tilted_platen.yaml --out out/macro_tilted_np2
# test: --set mesh.box.cells=[3,3,3] --set steps.end_time=0.3
# expect: steps.accepted = 5 +- 0
# expect: peak_compressive_stress_Pa = 586930.0412 +- 0.0001%
# expect: final.p_Pa = 544931.2017 +- 0.0001%
title: Tilted rough platen in a rigid mold
mesh:
  box: {dim: 3, cells: [6, 6, 6], lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}
material:
  model: cam_clay
  E: 1.0e9
  nu: 0.3
  M: 0.6
  beta: 1.0
  K: 1.0
  initial_plastic_strain: 1.0e-5
  hardening:
    measures: engineering_cauchy
    file: ../../data/thesis/table7_camclay_hardening.csv  # Table 7: eps_vol_pl, p_c_Pa
boundary:
  - {name: base, where: {z: min}, displacement: {z: 0}}
  - {name: wall_x, where: {x: both}, displacement: {x: 0}}
  - {name: wall_y, where: {y: both}, displacement: {y: 0}}
  - name: platen
    where: {z: max}
    displacement: {gradient: [[0, 0, 0], [0, 0, 0], [-1.0, 0, -1.0]], scale: {rate: 0.1}}
steps: {end_time: 1, dt: 0.05, dt_max: 0.1, output_interval: 0.25}
initial_volume_fraction: 0.5
