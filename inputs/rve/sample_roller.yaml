# The RVE of the FE2 roller (docs/roller.md, "The FE2 roller"): the material of
# inputs/rve/sample_thesis_material.yaml (Table 6 laws with k1 = 30e5 N/m, radii 1-4.5 mm,
# friction 0.2 in preparation and 0.1 after it) as a mat with no stress at rest, which a
# layer with a free surface needs: precompacted to 6e5 Pa, then unloaded to no stress.
# Swelling, pressure control by the cell servo to 6e5 Pa, a 1 % isotropic compaction that
# jams the packing and a settling stage servoed to 6e5 Pa with no shear, as the
# thesis-material sample is made; then the servo takes every stress component to zero,
# slowly, and the packing stays jammed: its contacts keep the plastic overlap of the
# precompaction and Luding's adhesion holds them. A last stage at a fixed cell shows it
# static. Precompacted to 1e5 Pa instead (--set stages[1].cell.pressure=1 ... ), it is
# jammed at rest too but has no quasi-static stress when it is loaded again: every hold
# of a reload runs to its cap and the stress depends on the hold.
#
# run: fe2dem dem inputs/rve/sample_roller.yaml --out out/sample_roller
# test: --set sample.generate.count=100 --set boundary.periodic.box=[0.05,0.05,0.05]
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
  # The cell's strain rate is rate x clamp(sigma / stress_scale, -1, 1) in 1/time unit: at
  # most 0.002 here, so that the packing unloads quasi-statically.
  - name: unload
    duration: 5
    cell:
      stress: {xx: 0, yy: 0, zz: 0, xy: 0, xz: 0, yz: 0}
      servo: {rate: 0.002, stress_scale: 6}
  - name: unstressed
    duration: 3
    cell:
      stress: {xx: 0, yy: 0, zz: 0, xy: 0, xz: 0, yz: 0}
      servo: {rate: 0.0005, stress_scale: 0.01}
  - name: hold
    duration: 2
run: {dt: 1.0e-4, record_every: 500}
