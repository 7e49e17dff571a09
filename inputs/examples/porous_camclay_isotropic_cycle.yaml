# Cam Clay with porous elasticity (docs/macro.md) through an isotropic load-unload cycle:
# one hexahedron whose nodes follow u = -s(t) X, so F = (1 - s) I; loaded to ln J = -0.2
# (s = 1 - exp(-0.2/3)) and unloaded to ln J = -0.15. Table 7's hardening (engineering
# strain and Cauchy pressure, turned into log strain and Kirchhoff pressure), kappa = 0.02,
# e0 = 0.8, p_t = 2 kPa. Closed form (kappa_hat = kappa/(1 + e0)): on loading
# -ln J = e_pl + kappa_hat ln((p_c(e_pl) + p_t)/p_t), which gives e_pl = 0.1205005433 at
# -ln J = 0.2; on unloading the Kirchhoff pressure is p_t (exp((-ln J - e_pl)/kappa_hat) - 1)
# = 26448.581 Pa, the Cauchy pressure 26448.581/exp(-0.15) = 30728.867 Pa. The expect lines
# are these closed-form values (bisection, 200 halvings), not the run's output.
#
# run: fe2dem macro inputs/examples/porous_camclay_isotropic_cycle.yaml --out out/porous_isotropic
# expect: final.eps_vol_plastic = 0.1205005433 +- 0.00001%
# expect: final.p_Pa = 30728.86705 +- 0.0001%
# expect: final.eps_vol = 0.1392920236 +- 0.000001%
title: Porous-elastic Cam Clay, isotropic load-unload (closed form)
mesh:
  box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}
material:
  model: cam_clay
  elasticity: {model: porous, kappa: 0.02, e0: 0.8, tensile_limit: 2.0e3, nu: 0.3}
  M: 0.6
  hardening:
    measures: engineering_cauchy
    file: ../../data/thesis/table7_camclay_hardening.csv  # Table 7: eps_vol_pl, p_c_Pa
boundary:
  - name: all
    where: {x: both}     # one cell: every node lies on an x face
    displacement:
      gradient: [[-1, 0, 0], [0, -1, 0], [0, 0, -1]]
      scale: {table: [[0, 0], [1, 0.0644930150], [2, 0.0487705755]]}
steps: {end_time: 2, dt: 0.02, dt_max: 0.02}
