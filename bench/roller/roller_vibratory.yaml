# A vibratory pass study (docs/roller.md "A drum with inertia"): the drum of the 8-pass study
# (R = 0.6 m, 25 kN/m static line load, towed, Coulomb friction 0.5) with the vibrating
# mass and exciter of a 10 t tandem roller's drum - 1430 kg per m of drum width (about 2.4 t
# over 1.68 m), a centrifugal force of 43 kN per m at 48 Hz (72 kN over 1.68 m: a nominal
# amplitude F0 / (m w^2) of 0.33 mm) - rolling at 1.2 m/s (4.3 km/h, 25 mm between impacts)
# over the same loose Table 7 Cam Clay layer, 50 mm on a rigid bonded base, 1 m long between
# fixed ends; two passes from x = 0.2 to 0.8 m and back, the load ramped on over 0.05 s.
# The layer is quasi-static (its own lowest vertical mode, c / 4h with the compaction
# modulus 1.8e7 Pa and 2000 kg/m^3, is near 470 Hz); the drum's height follows its equation
# of motion, Newmark's average acceleration at 16 steps per exciter period.
# bench/roller/vibratory runs it with the static drum and the variants beside it.
#
# run: fe2dem macro bench/roller/roller_vibratory.yaml --out out/roller_vibratory
title: Two vibratory roller passes over a loose Cam Clay layer
mesh:
  layer: {dim: 2, cells: [100, 8], lower: [0, 0], upper: [1.0, 0.05], grading: 0.5}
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
  path: {from: 0.2, to: 0.8, passes: 2, speed: 1.2, start: 0.05}
  line_load: 25.0e3
  friction: 0.5
  rotation: towed
  mass: 1430
  vibration: {force_amplitude: 43.0e3, frequency: 48}
steps: {end_time: 1.05, dt: 1.3e-3, dt_max: 1.3e-3, max_iterations: 50, output_interval: 0.1}
initial_volume_fraction: 0.5
