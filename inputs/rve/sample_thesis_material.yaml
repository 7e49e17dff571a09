# A periodic sample of the material `fe2dem calibrate` characterised
# (inputs/calibrate/thesis_material.yaml: Table 6 laws with k1 = 30e5 N/m, radii 1-4.5 mm,
# friction 0.2 in preparation and 0.1 in the test), prepared at the thesis's highest
# triaxial confinement, 6e5 Pa, the way inputs/rve/sample.yaml prepares its own: swelling,
# pressure control by the cell servo (zero shear stresses), a 1 % isotropic compaction that
# jams it, and a settling stage with the servo holding 6e5 Pa and no shear. 500 particles in
# a 0.0721 m cell, the calibration's size. The compare studies take it as the direct DEM's
# sample (with stages appended: `--set 'stages[5]={...}'`) and as the FE2 RVE (docs/compare.md).
#
# run: fe2dem dem inputs/rve/sample_thesis_material.yaml --out out/sample_thesis_material
# test: --set sample.generate.count=100 --set boundary.periodic.box=[0.05,0.05,0.05] --set stages[0].duration=1 --set stages[1].duration=0.5 --set stages[2].duration=0.5 --set stages[3].duration=1 --set stages[4].duration=1
units: {system: thesis, time_unit: 3.16227766016838e-3}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 30, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 20, mu: 0.1, gamma: 0.01}
background_damping: {translation: 0.01, rotation: 0.01}
boundary:
  periodic: {box: [0.0721, 0.0721, 0.0721]}
sample:
  generate: {count: 500, radius: {uniform: [0.001, 0.0045]}, speed: 0.05, seed: 11}
stages:
  - name: swelling
    duration: 4
    species: {particle: {sliding: {mu: 0.2}}}
    growth: {rate: 0.1, until_volume_fraction: 0.55}
  - name: pressure_control
    duration: 3
    species: {particle: {sliding: {mu: 0.2}}}
    cell:
      pressure: 6
      stress: {xy: 0, xz: 0, yz: 0}
      servo: {rate: 0.5}
  - name: relaxation
    duration: 2
    species: {particle: {sliding: {mu: 0.2}}}
    cell:
      pressure: 6
      stress: {xy: 0, xz: 0, yz: 0}
      servo: {rate: 0.5}
  - name: jamming
    duration: 5
    cell: {F: [[0.99, 0, 0], [0, 0.99, 0], [0, 0, 0.99]]}
  - name: settle
    duration: 5
    cell:
      pressure: 6
      stress: {xy: 0, xz: 0, yz: 0}
      servo: {rate: 0.05, stress_scale: 1}
run: {dt: 1.0e-4, record_every: 500}
