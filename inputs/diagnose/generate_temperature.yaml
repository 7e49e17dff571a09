# Synthetic data with a temperature-dependent mastic hidden in it (Arrhenius shift of a
# Maxwell binder), for `fe2dem diagnose`: one height and press speed at 10, 20 and 35 C,
# 2 % noise.
# run: fe2dem synthesize inputs/diagnose/generate_temperature.yaml --out out/synthetic_temperature
# expect: tests = 3 +- 0
# then: fe2dem diagnose out/synthetic_temperature/dataset.yaml --out out/diagnose_temperature
name: synthetic_temperature
# The data are made on the diagnosis's own packing (no generator block), so the packing
# scatter is no part of their misfit: noise_replicates 0 (docs/diagnose.md, model noise).
diagnosis: {model: compaction_model.yaml, box: 0.05, particles_per_box: 64, loading_time: 2, max_evaluations: 30,
            noise_replicates: 0}
tests:
  - {name: cold, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 10,
     strain: {max: 0.18, points: 50}}
  - {name: room, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     strain: {max: 0.18, points: 50}}
  - {name: warm, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 35,
     strain: {max: 0.18, points: 50}}
truth:
  k1: 25
  mu: 0.15
  scale: 1.5
  mechanism: {name: temperature_shift, tau_ref: 2.0, activation_energy: 1.2e5}
noise: {relative: 0.02, seed: 1}
