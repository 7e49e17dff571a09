# Synthetic data with a rate-dependent (Maxwell) mastic hidden in it, for `fe2dem
# diagnose`: one sample height pressed at three speeds (strain rate varied alone), 2 % noise.
# run: fe2dem synthesize inputs/diagnose/generate_rate.yaml --out out/synthetic_rate
# expect: tests = 3 +- 0
# then: fe2dem diagnose out/synthetic_rate/dataset.yaml --out out/diagnose_rate
name: synthetic_rate
# The data are made on the diagnosis's own packing (no generator block), so the packing
# scatter is no part of their misfit: noise_replicates 0 (docs/diagnose.md, model noise).
diagnosis: {model: compaction_model.yaml, box: 0.05, particles_per_box: 64, loading_time: 2, max_evaluations: 30,
            noise_replicates: 0}
tests:
  - {name: slow, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.0002, temperature_C: 20,
     strain: {max: 0.18, points: 50}}
  - {name: thesis_speed, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     strain: {max: 0.18, points: 50}}
  - {name: fast, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.004, temperature_C: 20,
     strain: {max: 0.18, points: 50}}
truth:
  k1: 25
  mu: 0.15
  scale: 1.5
  mechanism: {name: rate_mastic, tau: 2.0}
noise: {relative: 0.02, seed: 1}
