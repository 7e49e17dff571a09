# The prepared sample of the DEM RVE (docs/fe2.md): the thesis's preparation carried over
# to a triply periodic cell - swelling 1 (growth to a loose packing), then pressure control
# by the cell servo to p_ref = 1e5 Pa (1 in thesis units) with zero shear stresses, held
# there while the packing relaxes; then a 1 % isotropic compaction that jams it and a
# settling stage at fixed diagonal stretches with the shear stresses servoed to zero, so
# that the sample is static (at a fixed cell its stress holds) and free of shear. Table 6
# parameters (thesis units). Its final.h5 is the sample every integration point of an FE2
# run copies; `material: dem_rve` decks run it themselves when they are not given a sample.
#
# run: fe2dem dem inputs/rve/sample.yaml --out out/rve_sample
# test: --set sample.generate.count=100 --set stages[0].duration=1 --set stages[1].duration=0.5 --set stages[2].duration=0.5 --set stages[3].duration=1 --set stages[4].duration=1 --set boundary.periodic.box=[0.032,0.032,0.032]
# expect: volume_fraction_final = 0.4438734287 +- 0.0001%
# expect: final.pressure_Pa = 0.0003118900462 +- 0.0001%
units: {system: thesis, time_unit: 3.16227766016838e-3}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 20, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 20, mu: 0.2, gamma: 0.01}
background_damping: {translation: 0.01, rotation: 0.01}
boundary:
  periodic: {box: [0.05, 0.05, 0.05]}
sample:
  generate: {count: 500, radius: {uniform: [0.0015, 0.003]}, speed: 0.05, seed: 11}
stages:
  - name: swelling
    duration: 4
    growth: {rate: 0.1, until_volume_fraction: 0.55}
  - name: pressure_control
    duration: 3
    cell:
      pressure: 1
      stress: {xy: 0, xz: 0, yz: 0}
      servo: {rate: 0.5}
  - name: relaxation
    duration: 2
    cell:
      pressure: 1
      stress: {xy: 0, xz: 0, yz: 0}
      servo: {rate: 0.5}
  # At p_ref this loose packing is not jammed: the servo holds the stress by moving the
  # cell, and at a fixed cell the stress relaxes by 30-40 % within 2e4 steps (100 and 500
  # particles). A 1 % isotropic compaction jams it; the settled packing holds its stress.
  # The jamming leaves shear stresses (0.1 p at 100 particles), servoed away while it settles.
  - name: jamming
    duration: 5
    cell: {F: [[0.99, 0, 0], [0, 0.99, 0], [0, 0, 0.99]]}
  - name: settle
    duration: 5
    cell:
      stress: {xy: 0, xz: 0, yz: 0}
      servo: {rate: 0.05, stress_scale: 1}
run: {dt: 1.0e-4, record_every: 500}
