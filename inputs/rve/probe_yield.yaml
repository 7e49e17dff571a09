# A stress probe of the RVE of the calibrated material (inputs/rve/sample_thesis_material.yaml,
# prepared at 6e5 Pa): consolidated isotropically to 2.4e6 Pa (its preconsolidation), unloaded
# to 1.2e6 Pa, then loaded along a straight axisymmetric stress path towards (p, q) =
# (1.9e6, 9.5e5) Pa in 10 steps: the yield point is where its compliance along the probe
# jumps (docs/compare.md, "Yield points"). `fe2dem calibrate` runs it towards several targets
# and seeds (inputs/calibrate/thesis_material_all.yaml, `yield_points`).
#
# run: fe2dem probe inputs/rve/probe_yield.yaml --out out/probe_yield
# test: --set 'rve.set=["sample.generate.count=100","boundary.periodic.box=[0.05,0.05,0.05]","stages[0].duration=1","stages[1].duration=0.5","stages[2].duration=0.5","stages[3].duration=1","stages[4].duration=1"]' --set 'path=[{kind: isotropic, pressure: 1.2e6, steps: 1}, {kind: stress, p: 1.5e6, q: 3.0e5, steps: 1}]'
# expect: steps = 2 +- 0
rve:
  deck: sample_thesis_material.yaml
  set: ["sample.generate.seed=11"]
  inertial_number: 1.0e-2
  hold: {criterion: stress_window, tolerance: 3.0e-4, window: 200, max_steps: 5000, relaxation: fire, fire: {dt_max: 4}}
  tangent: condensed
path:
  - {kind: isotropic, pressure: 2.4e6, steps: 3}
  - {kind: isotropic, pressure: 1.2e6, steps: 1}
  - {kind: stress, p: 1.9e6, q: 9.5e5, steps: 10}
