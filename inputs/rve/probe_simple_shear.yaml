# Simple shear after compaction on the RVE of the calibrated material
# (inputs/rve/sample_thesis_material.yaml: prepared at 6e5 Pa): uniaxial strain to 5 %, then
# simple shear at that height, gamma = 0.2 in F_xz (constant volume): the FE2 point of
# inputs/compare/simple_shear.yaml, which the direct DEM run of the same sample measures.
# The holds are capped at 5000 steps (the settled packing creeps at a fixed cell, docs/fe2.md).
#
# run: fe2dem probe inputs/rve/probe_simple_shear.yaml --out out/probe_simple_shear
# test: --set 'rve.set=["sample.generate.count=100","boundary.periodic.box=[0.05,0.05,0.05]","stages[0].duration=1","stages[1].duration=0.5","stages[2].duration=0.5","stages[3].duration=1","stages[4].duration=1"]' --set path[0].steps=1 --set path[1].steps=2 --set path[1].strain=0.02
# expect: trials.count = 4 +- 0
rve:
  deck: sample_thesis_material.yaml
  inertial_number: 1.0e-2
  hold: {criterion: stress_window, tolerance: 3.0e-4, window: 200, max_steps: 5000, relaxation: fire, fire: {dt_max: 4}}
  tangent: condensed
path:
  - {kind: oedometric, strain: 0.05, steps: 5}
  - {kind: simple_shear, strain: 0.2, steps: 20}
