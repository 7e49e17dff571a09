# Isotropic load-unload cycles under stress control in six models: the DEM itself on a
# periodic sample of the calibrated material (inputs/rve/sample_thesis_material.yaml: 500
# particles prepared at 6e5 Pa), its cell servo taking the mean stress to 2.4e6 Pa and back to
# 6e5 twice, then to 4.8e6 and back (zero shear stresses; the reference); one Cam Clay point
# consolidated to 6e5 Pa on the same stress path (inputs/thesis/camclay_probe_isotropic_cycles.yaml),
# with the material calibrated from that DEM material (walled hydrostatic test), with the
# thesis's Table 7, and calibrated on the periodic hydrostatic test (the reference's own
# boundary, data/calibrated/thesis_material_periodic_camclay.yaml), the last once more with
# its yield surface at 1.0e6 Pa, where that calibration's hydrostatic curve reaches the
# sample's volume fraction (0.607: the sample is denser than the loose sample passing
# 6e5 Pa, 0.596; docs/compare.md), and with the elasticity tied to the yield pressure that
# the same test through two cycles calibrates
# (data/calibrated/thesis_material_periodic_tied_camclay.yaml), the yield surface again at 1.0e6 Pa,
# and the same with a subloading surface (subloading_u = 1800: the value at which its second
# cycle ratchets as much as the DEM seeds' mean, 0.0022; docs/compare.md); and
# FE2's material point, the same sample as an RVE driven quasi-statically, its isotropic
# stretch solved for at every step (inputs/rve/probe_isotropic_cycles.yaml). The curve is p
# against the volumetric strain from the sample's prepared state; comparison_branches.csv has
# each branch's strain change and modulus and each loop's work and ratchet. docs/compare.md.
#
# run: fe2dem compare inputs/compare/isotropic_cycles.yaml --out out/compare_isotropic_cycles
# test: --set 'models[0].set[6]=sample.generate.count=100' --set 'models[0].set[7]=boundary.periodic.box=[0.05,0.05,0.05]' --set 'models[0].set[8]=stages[0].duration=1' --set 'models[0].set[9]=stages[1].duration=0.5' --set 'models[0].set[10]=stages[2].duration=0.5' --set 'models[0].set[11]=stages[3].duration=1' --set 'models[0].set[12]=stages[4].duration=1' --set 'models[0].set[13]=stages[5].duration=1' --set 'models[0].set[14]=stages[6].duration=1' --set 'models[0].set[15]=stages[7].duration=1' --set 'models[0].set[16]=stages[8].duration=1' --set 'models[0].set[17]=stages[9].duration=1' --set 'models[0].set[18]=stages[10].duration=1' --set 'models[3].set=["rve.set=[\"sample.generate.count=100\",\"boundary.periodic.box=[0.05,0.05,0.05]\",\"stages[0].duration=1\",\"stages[1].duration=0.5\",\"stages[2].duration=0.5\",\"stages[3].duration=1\",\"stages[4].duration=1\"]","path[0].steps=1","path[1].steps=1","path[2].steps=1","path[3].steps=1","path[4].steps=1","path[5].steps=1"]' --quiet
title: isotropic load-unload cycles from 6e5 Pa
reference: DEM
x_label: volumetric strain from the prepared state
strains: [0.01, 0.02]
cycles: {reversal: 0.05}
models:
  - name: DEM
    command: dem
    deck: ../rve/sample_thesis_material.yaml
    set: ["stages[5]={name: load_1, duration: 3, cell: {pressure: 24, stress: {xy: 0, xz: 0, yz: 0}, servo: {rate: 0.005, stress_scale: 1}}}",
          "stages[6]={name: unload_1, duration: 3, cell: {pressure: 6, stress: {xy: 0, xz: 0, yz: 0}, servo: {rate: 0.005, stress_scale: 1}}}",
          "stages[7]={name: load_2, duration: 3, cell: {pressure: 24, stress: {xy: 0, xz: 0, yz: 0}, servo: {rate: 0.005, stress_scale: 1}}}",
          "stages[8]={name: unload_2, duration: 3, cell: {pressure: 6, stress: {xy: 0, xz: 0, yz: 0}, servo: {rate: 0.005, stress_scale: 1}}}",
          "stages[9]={name: load_3, duration: 4, cell: {pressure: 48, stress: {xy: 0, xz: 0, yz: 0}, servo: {rate: 0.005, stress_scale: 1}}}",
          "stages[10]={name: unload_3, duration: 3, cell: {pressure: 6, stress: {xy: 0, xz: 0, yz: 0}, servo: {rate: 0.005, stress_scale: 1}}}"]
    curve: {file: timeseries.csv, strain: volumetric_strain, stress: pressure_Pa, where: {column: stage, from: 5},
            rebase: true}
  - name: Cam Clay calibrated
    command: probe
    deck: ../thesis/camclay_probe_isotropic_cycles.yaml
    set: ["material={include: ../../data/calibrated/thesis_material_camclay.yaml, set: [initial_yield_pressure=6.0e5]}"]
    curve: {file: probe.csv, strain: eps_vol, stress: p}
  - name: Cam Clay Table 7
    command: probe
    deck: ../thesis/camclay_probe_isotropic_cycles.yaml
    curve: {file: probe.csv, strain: eps_vol, stress: p}
  - name: FE2
    command: probe
    deck: ../rve/probe_isotropic_cycles.yaml
    curve: {file: probe.csv, strain: eps_vol, stress: p}
  - name: Cam Clay periodic calibration
    command: probe
    deck: ../thesis/camclay_probe_isotropic_cycles.yaml
    set: ["material={include: ../../data/calibrated/thesis_material_periodic_camclay.yaml, set: [initial_yield_pressure=6.0e5]}"]
    curve: {file: probe.csv, strain: eps_vol, stress: p}
  - name: Cam Clay periodic yield at sample density
    command: probe
    deck: ../thesis/camclay_probe_isotropic_cycles.yaml
    set: ["material={include: ../../data/calibrated/thesis_material_periodic_camclay.yaml, set: [initial_yield_pressure=1.0e6]}"]
    curve: {file: probe.csv, strain: eps_vol, stress: p}
  - name: Cam Clay periodic tied elasticity
    command: probe
    deck: ../thesis/camclay_probe_isotropic_cycles.yaml
    set: ["material={include: ../../data/calibrated/thesis_material_periodic_tied_camclay.yaml, set: [initial_yield_pressure=1.0e6]}"]
    curve: {file: probe.csv, strain: eps_vol, stress: p}
  - name: Cam Clay periodic tied elasticity subloading
    command: probe
    deck: ../thesis/camclay_probe_isotropic_cycles.yaml
    set: ["material={include: ../../data/calibrated/thesis_material_periodic_tied_camclay.yaml, set: [initial_yield_pressure=1.0e6, subloading_u=1800]}"]
    curve: {file: probe.csv, strain: eps_vol, stress: p}
