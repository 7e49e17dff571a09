# One pass of a vibratory tandem-roller drum over a loose asphalt layer: the drum of the
# roller examples (R = 0.6 m, 25 kN/m static line load, towed, Coulomb friction 0.5) with a
# vibrating mass of 1430 kg per m of drum width and an exciter of 43 kN/m at 48 Hz (a 10 t
# tandem roller's drum), rolling at 1.2 m/s over Cam Clay with the thesis's Table 7
# hardening (M = 0.6, a 20 kPa tensile strength), 50 mm on a rigid bonded base, 0.6 m
# between fixed ends. The drum's height follows its equation of motion (Newmark's average
# acceleration, 16 steps per exciter period); the layer is quasi-static. Above the drum's
# resonance on this soft layer (about 22 Hz), the contact force swings between about 13
# and 38 kN/m in antiphase with the exciter and the pass compacts more than the static
# drum's (docs/roller.md, "A drum with inertia"; bench/roller/vibratory). At t = 0.07 the
# drum's load is P + F0 sin(2 pi f (t - 0.05)) = 14306.33 N/m.
#
# run: fe2dem macro inputs/examples/roller_vibratory.yaml --out out/roller_vibratory
# test: --set steps.end_time=0.07
# expect: final.drum.line_load_N_per_m = 14306.33 +- 0.001%
title: A vibratory roller pass over a loose Cam Clay layer
mesh:
  layer: {dim: 2, cells: [60, 8], lower: [0, 0], upper: [0.6, 0.05], grading: 0.5}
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
  path: {from: 0.15, to: 0.45, passes: 1, speed: 1.2, start: 0.05}
  line_load: 25.0e3
  friction: 0.5
  rotation: towed
  mass: 1430
  vibration: {force_amplitude: 43.0e3, frequency: 48}
steps: {end_time: 0.3, dt: 1.3e-3, dt_max: 1.3e-3, max_iterations: 50, output_interval: 0.05}
initial_volume_fraction: 0.5
