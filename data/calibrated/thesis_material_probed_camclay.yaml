# Cam Clay calibrated by `fe2dem calibrate inputs/calibrate/thesis_material_all.yaml` (fe2dem 0.1.0)
# from 27 DEM runs: the hydrostatic test inputs/thesis/hydrostatic.yaml and the
# triaxial test inputs/thesis/triaxial.yaml at 3 confinements, and 4 stress probes inputs/rve/probe_yield.yaml, seeds 1 2 3; 500 particles (hydrostatic run 1).
# kappa = 0.516489 +- 0.0568781, p_t = 3.42281e+07 +- 5.55177e+06 Pa, M = 0.865621 +- 0.035133 (mean +- sd over the seeds); beta = 2.91698 +- 0.317926 (stress probes); K = 0.852 +- 0.128172 (stress probes; at its bound in 3 of 3 seeds); flow_M = 1.57397 +- 0.0952436 (stress probes).
# This copy: the output of `fe2dem calibrate inputs/calibrate/thesis_material_all.yaml --out DIR`
# (993 s on 2 cores), DIR/camclay.yaml; DIR/summary.json holds the per-seed values
# (docs/compare.md). Use: material: {include: ../../data/calibrated/thesis_material_probed_camclay.yaml}
material:
  model: cam_clay
  elasticity: {model: porous, kappa: 0.5164885239, e0: 1.092906857, tensile_limit: 34228053.1, shear_modulus: 64850842.69}
  M: 0.8656212095
  flow_M: 1.573969715
  beta: 2.916983668
  K: 0.852
  tensile_strength: 2739.320193
  hardening:
    measures: log_kirchhoff
    points:  # eps_vol_pl, p_c (Pa): the seeds' mean
      - [0, 5632.504266]
      - [0.03581314123, 113455.4055]
      - [0.07162628246, 349865.4897]
      - [0.1074394237, 791221.4016]
      - [0.1432525649, 2475458.11]
      - [0.1790657061, 5278323.739]
      - [0.2148788474, 8673257.315]
      - [0.2506919886, 12513838.15]
      - [0.2865051298, 17533428.93]
      - [0.3223182711, 24658462.21]
      - [0.3581314123, 36596004.16]
