# Synthetic data whose design cannot tell a rate-dependent mastic from a temperature
# shift of the binder: the three tests were pressed at different speeds and at different
# temperatures, the warmer ones also the faster (strain rate and temperature vary
# together). A rate-dependent mastic is hidden, without any temperature dependence;
# 2 % noise. The diagnosis must say that the data cannot separate the two and name the
# test that would (another temperature at the same press speed).
# run: fe2dem synthesize inputs/diagnose/generate_confounded.yaml --out out/synthetic_confounded
# expect: tests = 3 +- 0
# then: fe2dem diagnose out/synthetic_confounded/dataset.yaml --out out/diagnose_confounded
name: synthetic_confounded
# The data are made on the diagnosis's own packing (no generator block), so the packing
# scatter is no part of their misfit: noise_replicates 0 (docs/diagnose.md, model noise).
diagnosis: {model: compaction_model.yaml, box: 0.05, particles_per_box: 64, loading_time: 2, max_evaluations: 30,
            noise_replicates: 0}
tests:
  - {name: cold_slow, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.3e-3, temperature_C: 10,
     strain: {max: 0.18, points: 50}}
  - {name: room, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.87e-3, temperature_C: 20,
     strain: {max: 0.18, points: 50}}
  - {name: warm_fast, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 2.5e-3, temperature_C: 30,
     strain: {max: 0.18, points: 50}}
truth:
  k1: 25
  mu: 0.15
  scale: 1.5
  mechanism: {name: rate_mastic, tau: 2.0}
noise: {relative: 0.02, seed: 1}
