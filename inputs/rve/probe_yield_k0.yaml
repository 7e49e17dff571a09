# A stress probe of the RVE of the calibrated material (inputs/rve/sample_thesis_material.yaml,
# prepared at 6e5 Pa) from a mold's state: compacted in uniaxial strain by 5 % (to about
# p = 3.9e6, q = 2.0e6 Pa, K0 = 0.6: the preconsolidation of a K0 loading), unloaded
# halfway along that stress ratio to (1.95e6, 1.0e6) Pa, then loaded along a straight
# axisymmetric stress path towards (p, q) = (2.6e6, 2.2e6) Pa in 10 steps; `fe2dem probe`
# prints the yield point and the plastic flow past it. bench/compare/k0_probes runs it
# towards five targets and three seeds, beside the isotropically consolidated probes of
# inputs/rve/probe_yield.yaml (docs/compare.md, "Yield points from a mold's state").
#
# run: fe2dem probe inputs/rve/probe_yield_k0.yaml --out out/probe_yield_k0
# test: --set 'rve.set=["sample.generate.count=100","boundary.periodic.box=[0.05,0.05,0.05]","stages[0].duration=1","stages[1].duration=0.5","stages[2].duration=0.5","stages[3].duration=1","stages[4].duration=1"]' --set 'path=[{kind: oedometric, strain: 0.01, steps: 1}, {kind: stress, p: 1.5e6, q: 3.0e5, steps: 1}]'
# expect: steps = 2 +- 0
rve:
  deck: sample_thesis_material.yaml
  set: ["sample.generate.seed=11"]
  inertial_number: 1.0e-2
  hold: {criterion: stress_window, tolerance: 3.0e-4, window: 200, max_steps: 5000, relaxation: fire, fire: {dt_max: 4}}
  tangent: condensed
path:
  - {kind: oedometric, strain: 0.05, steps: 5}
  - {kind: stress, p: 1.95e6, q: 1.0e6, steps: 2}
  - {kind: stress, p: 2.6e6, q: 2.2e6, steps: 10}
