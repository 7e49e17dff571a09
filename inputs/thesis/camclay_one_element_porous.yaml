# The thesis's one-element mold compaction (inputs/thesis/camclay_one_element.yaml: sides
# confined, bottom fixed, top down to eps = 0.2 and back up as a platen) with Cam Clay's
# porous elasticity in place of the linear E, both calibrated from one DEM test: the
# hydrostatic compression inputs/thesis/hydrostatic.yaml (1331 particles, k1 = 30e5 N/m,
# mu = 0.1, walls in and out; `fe2dem dem inputs/thesis/hydrostatic.yaml`, summary
# stages[1].hydrostatic.porous_elasticity and hardening_porous.csv, rounded to 4 digits):
# the unloading branch gives kappa_hat = 0.1612 (kappa = 0.3213 with e0 = 0.9937, the
# sample's initial volume fraction 0.5016) and p_t = 2.681e7 Pa; the hardening table is
# its loading branch with that elastic part removed, in log strain and Kirchhoff pressure.
# M = 0.6 (the thesis's triaxial value). docs/thesis-reproduction.md compares it with the
# DEM mold compaction and with linear elasticity.
#
# run: fe2dem macro inputs/thesis/camclay_one_element_porous.yaml --out out/camclay_porous
title: Cam Clay one-element uniaxial compaction, porous elasticity from the DEM hydrostatic test
mesh:
  box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}
material:
  model: cam_clay
  elasticity: {model: porous, kappa: 0.3213, e0: 0.9937, tensile_limit: 2.681e7, nu: 0.3}
  M: 0.6
  hardening:
    measures: log_kirchhoff
    points: [[0, 5764], [0.02889, 1.208e5], [0.05777, 2.253e5], [0.08666, 5.957e5],
             [0.1155, 1.424e6], [0.1444, 3.559e6], [0.1733, 6.204e6], [0.2022, 9.192e6],
             [0.2311, 1.263e7], [0.2600, 1.652e7], [0.2889, 2.144e7]]
boundary:
  - {name: bottom, where: {z: min}, displacement: {z: 0}}
  - {name: side_x, where: {x: both}, displacement: {x: 0}}
  - {name: side_y, where: {y: both}, displacement: {y: 0}}
  - name: top
    where: {z: max}
    displacement: {z: {table: [[0, 0], [1, -0.02], [2, 0]]}}
    unilateral: true
steps: {end_time: 2, dt: 0.01, dt_max: 0.01, output_interval: 0.1}
initial_volume_fraction: 0.5016
