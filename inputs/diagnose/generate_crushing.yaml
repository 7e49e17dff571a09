# Synthetic data with particle crushing hidden in it (Weibull strengths, stones split
# above them), for `fe2dem diagnose`: three tests at the thesis's press speed, 2 % noise.
# run: fe2dem synthesize inputs/diagnose/generate_crushing.yaml --out out/synthetic_crushing
# expect: tests = 3 +- 0
# then: fe2dem diagnose out/synthetic_crushing/dataset.yaml --out out/diagnose_crushing
name: synthetic_crushing
# The data are made on the diagnosis's own packing (no generator block), so the packing
# scatter is no part of their misfit: noise_replicates 0 (docs/diagnose.md, model noise).
diagnosis: {model: compaction_model.yaml, box: 0.05, particles_per_box: 64, loading_time: 2, max_evaluations: 30,
            noise_replicates: 0}
tests:
  - {name: a, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     strain: {max: 0.18, points: 50}}
  - {name: b, mold_diameter: 0.1125, l0: 0.06, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     strain: {max: 0.18, points: 50}}
  - {name: c, mold_diameter: 0.1125, l0: 0.07, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     strain: {max: 0.18, points: 50}}
truth:
  k1: 25
  mu: 0.15
  scale: 1.5
  mechanism: {name: crushing, strength: 2.0e7}
noise: {relative: 0.02, seed: 1}
