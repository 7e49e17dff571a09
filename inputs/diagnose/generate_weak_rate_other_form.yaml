# A control with a weak rate effect only, made by a generator that differs in form from the
# diagnosis's forward model (as generate_wall_friction_other_form.yaml: another deck, 100
# particles per box, another packing seed, a haversine press): no wall friction, one
# height pressed at two speeds 4x apart, and a Maxwell mastic whose relaxation time makes
# the fast test's stress a few percent higher than the slow one's (bench/diagnose/weak_rate
# measures it). A diagnosis must report no significant discrepancy, or name rate_mastic
# with a held-out gain below 10 % (docs/diagnose.md).
# run: fe2dem synthesize inputs/diagnose/generate_weak_rate_other_form.yaml --out out/synthetic_weak_rate_other_form
# expect: tests = 2 +- 0
# then: fe2dem diagnose out/synthetic_weak_rate_other_form/dataset.yaml --out out/diagnose_weak_rate_other_form
name: synthetic_weak_rate_other_form
diagnosis: {model: compaction_model.yaml, box: 0.05, particles_per_box: 64, loading_time: 2, max_evaluations: 30,
            candidates: [wall_friction, rate_mastic, crushing]}
generator: {model: generator_model.yaml, particles_per_box: 100, seed: 7, press: haversine}
tests:
  - {name: slow, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.00087, temperature_C: 20,
     strain: {max: 0.18, points: 50}}
  - {name: fast, mold_diameter: 0.1125, l0: 0.065, initial_volume_fraction: 0.62, press_speed: 0.00348, temperature_C: 20,
     strain: {max: 0.18, points: 50}}
truth:
  k1: 25
  mu: 0.15
  scale: 1.5
  mechanism: {name: rate_mastic, tau: 0.1}
noise: {relative: 0.02, seed: 1}
