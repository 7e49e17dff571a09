# Cam Clay calibrated with the hydrostatic test in a periodic cell: the output of
# `fe2dem calibrate inputs/calibrate/thesis_material_periodic.yaml --out DIR` (578 s on 2 cores),
# DIR/camclay.yaml; DIR/summary.json holds the per-seed values (docs/compare.md). Use:
# material: {include: ../../data/calibrated/thesis_material_periodic_camclay.yaml}
# Cam Clay calibrated by `fe2dem calibrate inputs/calibrate/thesis_material_periodic.yaml` (fe2dem 0.1.0)
# from 12 DEM runs: the hydrostatic test inputs/thesis/hydrostatic_periodic.yaml and the
# triaxial test inputs/thesis/triaxial.yaml at 3 confinements, seeds 1 2 3; 500 particles (hydrostatic run 1).
# kappa = 1.0881 +- 0.160775, p_t = 1.62562e+08 +- 3.44978e+07 Pa, M = 0.865621 +- 0.035133 (mean +- sd over the seeds); beta and K not identified (1).
# Details: summary.json beside this file. Use: material: {include: camclay.yaml}
material:
  model: cam_clay
  elasticity: {model: porous, kappa: 1.088097273, e0: 0.7866545562, tensile_limit: 162561610.8, shear_modulus: 123642815.8}
  M: 0.8656212095
  beta: 1.0
  K: 1.0
  tensile_strength: 2739.320193
  hardening:
    measures: log_kirchhoff
    points:  # eps_vol_pl, p_c (Pa): the seeds' mean
      - [0, 5402.781721]
      - [0.02642037981, 159300.0312]
      - [0.05284075963, 404257.5594]
      - [0.07926113944, 1055088.446]
      - [0.1056815193, 2055494.006]
      - [0.1321018991, 5003978.497]
      - [0.1585222789, 8456562.719]
      - [0.1849426587, 12355927.74]
      - [0.2113630385, 17686010.9]
      - [0.2377834183, 30554472.39]
      - [0.2642037981, 82304993.12]
