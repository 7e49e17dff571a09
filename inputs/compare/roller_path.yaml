# A point under a passing drum (a rotation of the principal axes with compaction) in four
# models: the deformation history of the cell at mid-depth and mid-length of the Cam Clay
# roller example's layer under its first pass (data/roller_paths/camclay_roller_pass1_mid_depth.csv,
# bench/roller/point_history: the bow wave pushes the cell together along the layer and
# lifts it, then the drum presses it down and drags it forward; plane strain, y up) applied
# to samples at 6e5 Pa: the DEM itself on a periodic sample of the calibrated material
# (inputs/rve/sample_thesis_material.yaml, 500 particles; the cell follows the history over
# 40 t_u, the reference); one Cam Clay point consolidated to 6e5 Pa
# (inputs/thesis/camclay_probe_roller_path.yaml), calibrated and Table 7; FE2's material
# point, the same sample as an RVE, one quasi-static trial per row of the history
# (inputs/rve/probe_roller_path.yaml). The curve is the vertical stress -sigma_yy against the
# history's row (the drum from x = 0.03 to 0.39 m; the point at 0.3 m), with p beside it.
# docs/compare.md.
#
# run: fe2dem compare inputs/compare/roller_path.yaml --out out/compare_roller_path
# test: --set 'models[0].set[1]=sample.generate.count=100' --set 'models[0].set[2]=boundary.periodic.box=[0.05,0.05,0.05]' --set 'models[0].set[3]=stages[0].duration=1' --set 'models[0].set[4]=stages[1].duration=0.5' --set 'models[0].set[5]=stages[2].duration=0.5' --set 'models[0].set[6]=stages[3].duration=1' --set 'models[0].set[7]=stages[4].duration=1' --set 'models[0].set[8]=stages[5].duration=1' --set 'models[3].set=["rve.set=[\"sample.generate.count=100\",\"boundary.periodic.box=[0.05,0.05,0.05]\",\"stages[0].duration=1\",\"stages[1].duration=0.5\",\"stages[2].duration=0.5\",\"stages[3].duration=1\",\"stages[4].duration=1\"]","path={kind: table, F: [[1, 0.01, 0, 0, 0.99, 0, 0, 0, 1]]}"]' --set 'strains=[0.5, 1]' --quiet
title: a point under a passing drum (the roller example's first pass), from 6e5 Pa
x_label: row of the history (0.01 s of the pass each)
reference: DEM
strains: [8, 14, 20, 26, 36]
models:
  - name: DEM
    command: dem
    deck: ../rve/sample_thesis_material.yaml
    set: ["stages[5]={name: roller_path, duration: 40, cell: {F_table: ../../data/roller_paths/camclay_roller_pass1_mid_depth.csv}}"]
    # stage_time_s x 36 rows / 40 t_u (0.126491 s)
    curve: {file: timeseries.csv, strain: stage_time_s, strain_scale: 284.6050, stress: stress_yy_Pa, scale: -1,
            pressure: pressure_Pa, where: {column: stage, value: 5}}
  - name: Cam Clay calibrated
    command: probe
    deck: ../thesis/camclay_probe_roller_path.yaml
    set: ["material={include: ../../data/calibrated/thesis_material_camclay.yaml, set: [initial_yield_pressure=6.0e5]}"]
    curve: {file: probe.csv, strain: step, stress: syy, scale: -1, pressure: p}
  - name: Cam Clay Table 7
    command: probe
    deck: ../thesis/camclay_probe_roller_path.yaml
    curve: {file: probe.csv, strain: step, stress: syy, scale: -1, pressure: p}
  - name: FE2
    command: probe
    deck: ../rve/probe_roller_path.yaml
    curve: {file: probe.csv, strain: step, stress: syy, scale: -1, pressure: p}
