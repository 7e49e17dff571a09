# Isotropic load-unload cycles under stress control on the RVE of the calibrated material
# (inputs/rve/sample_thesis_material.yaml: prepared at 6e5 Pa): the mean stress to 2.4e6 Pa
# and back to 6e5 twice, then to 4.8e6 and back, each branch in 4 steps solved for the
# isotropic stretch: the FE2 point of inputs/compare/isotropic_cycles.yaml, which the direct
# DEM run of the same sample measures. The holds are capped at 5000 steps (docs/fe2.md).
#
# run: fe2dem probe inputs/rve/probe_isotropic_cycles.yaml --out out/probe_isotropic_cycles
# test: --set 'rve.set=["sample.generate.count=100","boundary.periodic.box=[0.05,0.05,0.05]","stages[0].duration=1","stages[1].duration=0.5","stages[2].duration=0.5","stages[3].duration=1","stages[4].duration=1"]' --set 'path=[{kind: isotropic, pressure: 1.2e6, steps: 1}, {kind: isotropic, pressure: 6.0e5, steps: 1}]'
# expect: steps = 2 +- 0
rve:
  deck: sample_thesis_material.yaml
  inertial_number: 1.0e-2
  hold: {criterion: stress_window, tolerance: 3.0e-4, window: 200, max_steps: 5000, relaxation: fire, fire: {dt_max: 4}}
  tangent: condensed
path:
  - {kind: isotropic, pressure: 2.4e6, steps: 4}
  - {kind: isotropic, pressure: 6.0e5, steps: 4}
  - {kind: isotropic, pressure: 2.4e6, steps: 4}
  - {kind: isotropic, pressure: 6.0e5, steps: 4}
  - {kind: isotropic, pressure: 4.8e6, steps: 4}
  - {kind: isotropic, pressure: 6.0e5, steps: 4}
