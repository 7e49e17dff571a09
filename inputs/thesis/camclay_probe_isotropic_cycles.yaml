# Isotropic load-unload cycles on one Cam Clay point under stress control: consolidated to
# 6e5 Pa (its yield surface there), then the mean stress to 2.4e6 Pa and back to 6e5 twice,
# and a third cycle to 4.8e6 Pa: the path of inputs/compare/isotropic_cycles.yaml, which runs
# this deck also with the calibrated material. The thesis's Table 7 material with M = 0.6.
#
# run: fe2dem probe inputs/thesis/camclay_probe_isotropic_cycles.yaml --out out/camclay_probe_isotropic_cycles
# expect: consolidation.pressure_Pa = 6.0e5 +- 1e-3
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
path:
  - {kind: isotropic, pressure: 2.4e6, steps: 8}
  - {kind: isotropic, pressure: 6.0e5, steps: 8}
  - {kind: isotropic, pressure: 2.4e6, steps: 8}
  - {kind: isotropic, pressure: 6.0e5, steps: 8}
  - {kind: isotropic, pressure: 4.8e6, steps: 8}
  - {kind: isotropic, pressure: 6.0e5, steps: 8}
