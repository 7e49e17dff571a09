# Synthetic data with friction between sample and mold wall hidden in it (Janssen), for
# `fe2dem diagnose`: three tests of one mixture at the thesis's press speed, two heights
# (the taller one also records the bottom platen), 2 % noise.
# run: fe2dem synthesize inputs/diagnose/generate_wall_friction.yaml --out out/synthetic_wall_friction
# expect: tests = 3 +- 0
# then: fe2dem diagnose out/synthetic_wall_friction/dataset.yaml --out out/diagnose_wall_friction
name: synthetic_wall_friction
# The data are made on the diagnosis's own packing (no generator block), so the packing
# scatter is no part of their misfit: noise_replicates 0 (docs/diagnose.md, model noise).
diagnosis: {model: compaction_model.yaml, box: 0.05, particles_per_box: 64, loading_time: 2, max_evaluations: 30,
            noise_replicates: 0}
tests:
  - {name: normal, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     strain: {max: 0.18, points: 50}}
  - {name: normal_repeat, mold_diameter: 0.1125, l0: 0.06, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     strain: {max: 0.17, points: 50}}
  - {name: tall, mold_diameter: 0.1125, l0: 0.122, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     other_platen: true, strain: {max: 0.18, points: 50}}
truth:
  k1: 25
  mu: 0.15
  scale: 1.5
  mechanism: {name: wall_friction, mu_wall: 0.3}
noise: {relative: 0.02, seed: 1}
