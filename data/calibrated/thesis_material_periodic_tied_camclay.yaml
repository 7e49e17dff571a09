# Cam Clay calibrated with the periodic hydrostatic test driven through two load-unload
# cycles (at about 2.4 and 10 MPa) and its elasticity tied to the yield pressure: the output of
# `ELASTICITY=tied bench/compare/cycles_calibration` (fe2dem calibrate
# inputs/calibrate/thesis_material_periodic.yaml with the cycles path and `elasticity: tied`,
# 761 s on 2 cores), DIR/calibration/camclay.yaml; DIR/calibration/summary.json holds the
# per-seed values (docs/compare.md, "Porous elasticity from several unloadings"). Use:
# material: {include: ../../data/calibrated/thesis_material_periodic_tied_camclay.yaml}
# Cam Clay calibrated by `fe2dem calibrate inputs/calibrate/thesis_material_periodic.yaml` (fe2dem 0.1.0)
# from 12 DEM runs: the hydrostatic test inputs/thesis/hydrostatic_periodic.yaml and the
# triaxial test inputs/thesis/triaxial.yaml at 3 confinements, seeds 1 2 3; 500 particles (hydrostatic run 1).
# kappa = 0.957167 +- 0.146387, p_t = 1.3757e+08 +- 3.14342e+07 Pa (Abaqus's law; the material's, tied to the yield pressure: kappa = 1.0647 +- 0.148364 at p_c = 9.29026e+07 Pa, p_t/p_c = 1.71046 +- 0.335738, m = 0.290649 +- 0.0112104), M = 0.865621 +- 0.035133 (mean +- sd over the seeds); beta = 1 (not identified); K = 1 (not identified); flow_M = 0, associated (not identified).
# Details: summary.json beside this file. Use: material: {include: camclay.yaml}
material:
  model: cam_clay
  elasticity: {model: porous, kappa: 1.064698594, e0: 0.7866545562, tensile_limit_ratio: 1.71046028, modulus_exponent: 0.2906493288, reference_pressure: 92902623.04, shear_modulus: 55994010.23}
  M: 0.8656212095
  flow_M: 0
  beta: 1
  K: 1
  tensile_strength: 2739.320193
  hardening:
    measures: log_kirchhoff
    points:  # eps_vol_pl, p_c (Pa): the seeds' mean
      - [0, 18619.47228]
      - [0.02657105098, 191706.191]
      - [0.05314210197, 450075.1541]
      - [0.07971315295, 1482002.722]
      - [0.1062842039, 3351451.079]
      - [0.1328552549, 7296534.388]
      - [0.1594263059, 11272640.93]
      - [0.1859973569, 16473190.07]
      - [0.2125684079, 25676072.58]
      - [0.2391394589, 50442486.06]
      - [0.2657105098, 86709072.88]
