# RVE stress probing (docs/fe2.md): the prepared periodic sample of inputs/rve/sample.yaml
# under uniaxial strain (oedometric) to 10 % axial strain in 20 steps; the condensed
# tangent is checked against finite differences every 5 steps.
#
# run: fe2dem probe inputs/rve/probe_oedometric.yaml --out out/probe_oedometric
# test: --set 'rve.set=["sample.generate.count=100","boundary.periodic.box=[0.032,0.032,0.032]"]' --set path.steps=2 --set path.strain=0.01 --set tangent_check_every=0
# expect: trials.count = 3 +- 0
# expect: particles = 100 +- 0
rve:
  deck: sample.yaml
  inertial_number: 1.0e-2
  hold: {criterion: stress_window, tolerance: 3.0e-4, window: 200, max_steps: 20000, relaxation: fire, fire: {dt_max: 4}}
  tangent: condensed
path: {kind: oedometric, strain: 0.1, steps: 20}
tangent_check_every: 5
