# Synthetic data with friction between sample and mold wall hidden in it, made by a
# generator that differs in form from the diagnosis's forward model: another model deck
# (generator_model.yaml: twice the damping, a slower swelling, a stiffer tangential
# spring), more particles per box (100 against 64), another packing seed, and a haversine
# press (its speed varies along the stroke; the time column records it). Three tests, two
# heights, 2 % noise.
# run: fe2dem synthesize inputs/diagnose/generate_wall_friction_other_form.yaml --out out/synthetic_wall_friction_other_form
# expect: tests = 3 +- 0
# then: fe2dem diagnose out/synthetic_wall_friction_other_form/dataset.yaml --out out/diagnose_wall_friction_other_form
name: synthetic_wall_friction_other_form
diagnosis: {model: compaction_model.yaml, box: 0.05, particles_per_box: 64, loading_time: 2, max_evaluations: 30,
            candidates: [wall_friction, rate_mastic, crushing]}
generator: {model: generator_model.yaml, particles_per_box: 100, seed: 7, press: haversine}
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
