# The roller study's default (issue 16, docs/roller.md "The 8-pass study"): a towed tandem-
# roller drum (R = 0.6 m, 25 kN/m, Coulomb friction 0.5) rolls 8 passes back and forth over
# a loose asphalt layer - Cam Clay with the thesis's Table 7 hardening, M = 0.6, a 20 kPa
# hydrostatic tensile strength - 50 mm thick on a rigid, bonded base, 2 m long between
# fixed ends. The drum is set down at x = 0.2 m (its load ramped on over 0.05 s) and turns
# on the layer at 0.2 and 1.8 m, as a roller reverses on the mat: the rolled zone is 1.6 m,
# more than 10 contact lengths of ~0.14 m, and the turns stay 0.2 m from the ends. (Rolling
# over the ends onto abutments instead, on 1.5 m, also runs its 8 passes: docs/roller.md.)
# Mesh: 200 x 8 cells (10 mm along the path, graded from 8.6 mm at the base to 4.3 mm under
# the surface; the contact spans ~14 cells). Against 10 mm -> 5 mm cells the first pass of
# the 1.5 m layer between abutments differed by 3.9 % in the zone's volumetric strain,
# 1.2 % in the rut, 2.8 % in the sinkage and 8 % in the bow wave. The standard element
# locks where the layer flows: with `element: {fbar: 0.9}` the first two passes compact
# 7-9 % more and the 8 passes end at the same density (docs/roller.md, "Locking").
#
# run: fe2dem macro bench/roller/roller_8_passes.yaml --out out/roller_8_passes
title: Eight roller passes over a loose Cam Clay layer
mesh:
  layer: {dim: 2, cells: [200, 8], lower: [0, 0], upper: [2.0, 0.05], grading: 0.5}
material:
  model: cam_clay
  E: 1.0e9
  nu: 0.3
  M: 0.6
  beta: 1.0
  K: 1.0
  initial_plastic_strain: 1.0e-5
  tensile_strength: 2.0e4
  hardening:
    measures: engineering_cauchy
    file: ../../data/thesis/table7_camclay_hardening.csv  # Table 7: eps_vol_pl, p_c_Pa
boundary:
  - {name: base, where: {y: min}, displacement: {x: 0, y: 0}}
  - {name: ends, where: {x: both}, displacement: {x: 0}}
drum:
  radius: 0.6
  path: {from: 0.2, to: 1.8, passes: 8, speed: 1.0, start: 0.05}
  line_load: 25.0e3
  friction: 0.5
  rotation: towed
steps: {end_time: 12.85, dt: 0.0025, max_iterations: 50, output_interval: 0.2}
initial_volume_fraction: 0.5
