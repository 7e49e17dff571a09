# Two passes of a towed tandem-roller drum (R = 0.6 m, 25 kN/m, Coulomb friction 0.5) over
# a loose asphalt layer: Cam Clay with the thesis's Table 7 hardening and M = 0.6 (section
# 6.2), 50 mm on a rigid, bonded base, 0.6 m long between rigid abutments. The drum starts
# on the left abutment with its full load, rolls over the edge onto the layer, along it and
# onto the right abutment, and back. The layer has almost no strength at the surface
# (p_c(0) = 5 kPa), so the drum sinks some millimetres and pushes a bow wave ahead of it.
# A hydrostatic tensile strength of 20 kPa (the mastic's cohesion; Abaqus's tension
# hardening) keeps the unstressed surface off the yield surface's apex; the contact penalty
# is the material's compaction modulus (docs/roller.md: what the loose surface needs).
# The standard element locks where the layer flows: `--set 'element={fbar: 0.9}'` (F-bar)
# compacts the first pass 1.9 times as much (docs/roller.md, "Locking").
#
# run: fe2dem macro inputs/examples/roller_camclay.yaml --out out/roller_camclay
# test: --set drum.path.passes=1 --set drum.path.to=0.05 --set steps.end_time=0.12
# expect: final.drum.line_load_N_per_m = 25000 +- 0.001%
title: Two roller passes over a loose Cam Clay layer
mesh:
  layer: {dim: 2, cells: [120, 8], lower: [0, 0], upper: [0.6, 0.05], grading: 0.5}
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
  path: {from: -0.05, to: 0.65, passes: 2, speed: 1.0, start: 0.02}
  line_load: 25.0e3
  abutments: true
  friction: 0.5
  rotation: towed
steps: {end_time: 1.42, dt: 0.0025, max_iterations: 50, output_interval: 0.05}
initial_volume_fraction: 0.5
