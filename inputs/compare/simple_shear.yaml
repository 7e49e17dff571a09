# Simple shear after compaction (a rotation of the principal axes) in several models: the DEM
# itself on a periodic sample of the calibrated material (inputs/rve/sample_thesis_material.yaml:
# 500 particles prepared at 6e5 Pa), compacted in uniaxial strain to 5 % and then sheared at
# that height to gamma = 0.2 (F_xz; constant volume), the cell deformed at a constant rate
# (inertial number ~1e-3; the reference); one Cam Clay point on the same path after an
# isotropic consolidation to 6e5 Pa (inputs/thesis/camclay_probe_simple_shear.yaml), with the
# material calibrated from that DEM material, with the thesis's Table 7 (M = 0.6), and with
# the calibrated material given the stress probes' beta, K and flow_M
# (data/calibrated/thesis_material_probed_camclay.yaml, the last row); and
# FE2's material point, the same sample as an RVE driven quasi-statically in 25 steps
# (inputs/rve/probe_simple_shear.yaml; a homogeneous FE2 element is its RVE). The curve is the
# shear stress sigma_xz against gamma, with p beside it for the stress ratio. docs/compare.md.
#
# run: fe2dem compare inputs/compare/simple_shear.yaml --out out/compare_simple_shear
# test: --set 'models[0].set[2]=sample.generate.count=100' --set 'models[0].set[3]=boundary.periodic.box=[0.05,0.05,0.05]' --set 'models[0].set[4]=stages[0].duration=1' --set 'models[0].set[5]=stages[1].duration=0.5' --set 'models[0].set[6]=stages[2].duration=0.5' --set 'models[0].set[7]=stages[3].duration=1' --set 'models[0].set[8]=stages[4].duration=1' --set 'models[0].set[9]=stages[5].duration=0.5' --set 'models[0].set[10]=stages[6].duration=1' --set 'models[3].set=["rve.set=[\"sample.generate.count=100\",\"boundary.periodic.box=[0.05,0.05,0.05]\",\"stages[0].duration=1\",\"stages[1].duration=0.5\",\"stages[2].duration=0.5\",\"stages[3].duration=1\",\"stages[4].duration=1\"]","path[0].steps=1","path[1].steps=2"]' --quiet
title: simple shear after uniaxial compaction at 6e5 Pa
reference: DEM
strains: [0.02, 0.05, 0.1, 0.2]
models:
  - name: DEM
    command: dem
    deck: ../rve/sample_thesis_material.yaml
    set: ["stages[5]={name: compaction, duration: 5, cell: {F: [[1, 0, 0], [0, 1, 0], [0, 0, 0.95]]}}",
          "stages[6]={name: simple_shear, duration: 20, cell: {F: [[1, 0, 0.2], [0, 1, 0], [0, 0, 1]]}}"]
    curve: {file: timeseries.csv, strain: stage_shear_strain_xz, stress: stress_xz_Pa, pressure: pressure_Pa,
            where: {column: stage, value: 6}}
  - name: Cam Clay calibrated
    command: probe
    deck: ../thesis/camclay_probe_simple_shear.yaml
    set: ["material={include: ../../data/calibrated/thesis_material_camclay.yaml, set: [initial_yield_pressure=6.0e5]}"]
    curve: {file: probe.csv, strain: segment_shear_strain_xz, stress: sxz, pressure: p, where: {column: segment, value: 2}}
  - name: Cam Clay Table 7
    command: probe
    deck: ../thesis/camclay_probe_simple_shear.yaml
    curve: {file: probe.csv, strain: segment_shear_strain_xz, stress: sxz, pressure: p, where: {column: segment, value: 2}}
  - name: FE2
    command: probe
    deck: ../rve/probe_simple_shear.yaml
    curve: {file: probe.csv, strain: segment_shear_strain_xz, stress: sxz, pressure: p, where: {column: segment, value: 2}}
  - name: Cam Clay probed
    command: probe
    deck: ../thesis/camclay_probe_simple_shear.yaml
    set: ["material={include: ../../data/calibrated/thesis_material_probed_camclay.yaml, set: [initial_yield_pressure=6.0e5]}"]
    curve: {file: probe.csv, strain: segment_shear_strain_xz, stress: sxz, pressure: p, where: {column: segment, value: 2}}
