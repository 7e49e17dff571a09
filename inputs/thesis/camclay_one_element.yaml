# The thesis's Abaqus study (section 6.4): one trilinear hexahedron with the Cam Clay model,
# sides confined in x and y, bottom fixed, the top moved down to the DEM compaction's strain
# (eps = 0.2, as in inputs/thesis/swelling_compaction_1331.yaml) and back up; the top is a
# platen that lets go once the sample no longer pushes on it, so the unloading branch ends
# at zero stress with the residual strain. Reference parameters: M = 1, beta = 1, K = 1,
# E = 1e9 Pa, nu = 0.3, eps_in^pl = 1e-5, the hardening of Table 7 (DEM hydrostatic test,
# engineering volumetric strain and Cauchy pressure, turned into the model's logarithmic
# strain and Kirchhoff pressure). The parametric study is inputs/thesis/sweeps/camclay_*.yaml.
#
# run: fe2dem macro inputs/thesis/camclay_one_element.yaml --out out/camclay_one_element
# expect: steps.accepted = 200 +- 0
# expect: peak_compressive_stress_Pa = 11264012.52 +- 0.0001%
# expect: final.p_Pa = 2309078.789 +- 0.0001%
title: Cam Clay one-element uniaxial compaction (thesis section 6.4)
mesh:
  box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}
material:
  model: cam_clay
  E: 1.0e9
  nu: 0.3
  M: 1.0
  beta: 1.0
  K: 1.0
  initial_plastic_strain: 1.0e-5
  hardening:
    measures: engineering_cauchy
    file: ../../data/thesis/table7_camclay_hardening.csv  # Table 7: eps_vol_pl, p_c_Pa
boundary:
  - {name: bottom, where: {z: min}, displacement: {z: 0}}
  - {name: side_x, where: {x: both}, displacement: {x: 0}}
  - {name: side_y, where: {y: both}, displacement: {y: 0}}
  - name: top
    where: {z: max}
    displacement: {z: {table: [[0, 0], [1, -0.02], [2, 0]]}}
    unilateral: true
steps: {end_time: 2, dt: 0.01, dt_max: 0.01, output_interval: 0.1}
initial_volume_fraction: 0.5
