# Base of the malformed-input corpus (tests/corpus): the RVE sample deck a probe base names
# (inputs/rve/sample.yaml at 64 particles).
units: {system: thesis, time_unit: 3.16227766016838e-3}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 20, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 20, mu: 0.2, gamma: 0.01}
background_damping: {translation: 0.01, rotation: 0.01}
boundary:
  periodic: {box: [0.025, 0.025, 0.025]}
sample:
  generate: {count: 64, radius: {uniform: [0.0015, 0.003]}, speed: 0.05, seed: 11}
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
  - name: jamming
    duration: 5
    cell: {F: [[0.99, 0, 0], [0, 0.99, 0], [0, 0, 0.99]]}
  - name: settle
    duration: 5
    cell:
      stress: {xy: 0, xz: 0, yz: 0}
      servo: {rate: 0.05, stress_scale: 1}
run: {dt: 1.0e-4, record_every: 500}
