# A periodic RVE-style cell: swelling in a triply periodic cube, then a drained
# triaxial-like path - the cell shortens along z at a constant rate of F while a servo
# holds the lateral Cauchy stresses at -p (mixed control). No walls: the stress is the
# Love-Weber average over the cell. Table 6 parameters, thesis units.
#
# run: fe2dem dem inputs/examples/periodic_triaxial.yaml --out out/periodic_triaxial
# test: --set sample.generate.count=216 --set stages[0].duration=2 --set stages[1].duration=0.5 --set stages[2].duration=0.5
# expect: volume_fraction_final = 0.306808665 +- 0.0001%
# expect: final.pressure_Pa = 219524.317 +- 0.0001%
units: {system: thesis, time_unit: 3.16227766016838e-3}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 20, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 20, mu: 0.2, gamma: 0.01}
background_damping: {translation: 0.01, rotation: 0.01}
boundary:
  periodic: {box: [0.06, 0.06, 0.06]}
sample:
  generate: {count: 512, radius: {uniform: [0.001, 0.0035]}, speed: 0.05, seed: 2}
stages:
  - name: swelling
    duration: 5
    growth: {rate: 0.1, until_volume_fraction: 0.58}
  - name: relaxation
    duration: 1
  - name: triaxial
    duration: 5
    cell:
      F: [[1, 0, 0], [0, 1, 0], [0, 0, 0.9]]
      stress: {xx: -10, yy: -10}   # -1 MPa: 10 x 1e5 Pa in thesis units
      servo: {rate: 1.0}   # proportional servo: steady error ~ (needed rate) / rate
run: {dt: 1.0e-4, record_every: 200, snapshot_every: 10000}
