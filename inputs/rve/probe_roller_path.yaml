# A point under a passing drum, on the RVE of the calibrated material
# (inputs/rve/sample_thesis_material.yaml: prepared at 6e5 Pa): the deformation history of
# the cell at mid-depth and mid-length of the Cam Clay roller example's layer under the
# first pass (data/roller_paths/camclay_roller_pass1_mid_depth.csv, 36 steps: the bow wave
# pushes it together along the layer and lifts it, then the drum presses it down and drags
# it forward), one RVE trial per row: the FE2 point of inputs/compare/roller_path.yaml.
# The holds are capped at 5000 steps (the settled packing creeps at a fixed cell, docs/fe2.md).
#
# run: fe2dem probe inputs/rve/probe_roller_path.yaml --out out/probe_roller_path
# test: --set 'rve.set=["sample.generate.count=100","boundary.periodic.box=[0.05,0.05,0.05]","stages[0].duration=1","stages[1].duration=0.5","stages[2].duration=0.5","stages[3].duration=1","stages[4].duration=1"]' --set 'path={kind: table, F: [[1, 0.01, 0, 0, 0.99, 0, 0, 0, 1]]}'
# expect: trials.count = 2 +- 0
rve:
  deck: sample_thesis_material.yaml
  inertial_number: 1.0e-2
  hold: {criterion: stress_window, tolerance: 3.0e-4, window: 200, max_steps: 5000, relaxation: fire, fire: {dt_max: 4}}
  tangent: condensed
path: {kind: table, file: ../../data/roller_paths/camclay_roller_pass1_mid_depth.csv}
