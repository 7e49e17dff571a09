# Simple shear after compaction on one Cam Clay point: consolidated isotropically to 6e5 Pa
# (its yield surface there, the plastic strain where the hardening table reaches it),
# uniaxial strain to 5 %, then simple shear at that height, gamma = 0.2 in F_xz (constant
# volume): the path of inputs/compare/simple_shear.yaml, which runs this deck also with the
# calibrated material. The thesis's Table 7 material with M = 0.6 (eq. 42).
#
# run: fe2dem probe inputs/thesis/camclay_probe_simple_shear.yaml --out out/camclay_probe_simple_shear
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
  - {kind: oedometric, strain: 0.05, steps: 5}
  - {kind: simple_shear, strain: 0.2, steps: 20}
