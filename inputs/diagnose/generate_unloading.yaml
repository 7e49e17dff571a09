# Synthetic data with an unloading stiffness k2* other than the model deck's hidden in it,
# for `fe2dem diagnose`: three tests loaded to 16-18 % and unloaded (the elastic recovery
# recorded), 2 % noise. Data that unload make k2*/k1 a baseline parameter: the diagnosis
# must recover it there and name no mechanism.
# run: fe2dem synthesize inputs/diagnose/generate_unloading.yaml --out out/synthetic_unloading
# expect: tests = 3 +- 0
# then: fe2dem diagnose out/synthetic_unloading/dataset.yaml --out out/diagnose_unloading
name: synthetic_unloading
# The data are made on the diagnosis's own packing (no generator block), so the packing
# scatter is no part of their misfit: noise_replicates 0 (docs/diagnose.md, model noise).
diagnosis: {model: compaction_model.yaml, box: 0.05, particles_per_box: 64, loading_time: 2, max_evaluations: 30,
            noise_replicates: 0}
tests:
  - {name: a, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     strain: {max: 0.18, points: 50, unload_to: 0.165, unload_points: 20}}
  - {name: b, mold_diameter: 0.1125, l0: 0.06, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     strain: {max: 0.16, points: 50, unload_to: 0.145, unload_points: 20}}
  - {name: c, mold_diameter: 0.1125, l0: 0.07, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     strain: {max: 0.17, points: 50, unload_to: 0.155, unload_points: 20}}
truth:
  k1: 25
  mu: 0.15
  scale: 1.5
  k2_over_k1: 15
noise: {relative: 0.02, seed: 1}
