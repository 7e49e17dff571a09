# A point under a passing drum on one Cam Clay point: consolidated isotropically to 6e5 Pa
# (its yield surface there), then the deformation history of the cell at mid-depth and
# mid-length of the Cam Clay roller example's layer under the first pass
# (data/roller_paths/camclay_roller_pass1_mid_depth.csv): the path of
# inputs/compare/roller_path.yaml, which runs this deck also with the calibrated material.
# The thesis's Table 7 material with M = 0.6 (eq. 42).
#
# run: fe2dem probe inputs/thesis/camclay_probe_roller_path.yaml --out out/camclay_probe_roller_path
# expect: consolidation.pressure_Pa = 6.0e5 +- 1e-3
# expect: steps = 36 +- 0
material:
  model: cam_clay
  E: 1.0e9
  nu: 0.3
  M: 0.6
  beta: 1.0
  K: 1.0
  initial_yield_pressure: 6.0e5
  hardening:
    measures: engineering_cauchy
    file: ../../data/thesis/table7_camclay_hardening.csv  # Table 7: eps_vol_pl, p_c_Pa
consolidate: {pressure: 6.0e5, steps: 5}
path: {kind: table, file: ../../data/roller_paths/camclay_roller_pass1_mid_depth.csv}
