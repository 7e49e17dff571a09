# Base of the malformed-input corpus (tests/corpus): a small valid RVE probe (the 64-particle
# sample of rve_sample.yaml, one 1 % oedometric step, no tangent check).
rve:
  deck: rve_sample.yaml
  inertial_number: 1.0e-2
  hold: {criterion: stress_window, tolerance: 3.0e-4, window: 200, max_steps: 2000, relaxation: fire, fire: {dt_max: 4}}
  tangent: condensed
path: {kind: oedometric, strain: 0.01, steps: 1}
tangent_check_every: 0
