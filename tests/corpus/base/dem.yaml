# Base of the malformed-input corpus (tests/corpus): a small valid DEM deck (27 particles,
# a swelling and a compaction by a sinusoidal top wall) that make_corpus.py mutates.
units: {system: thesis, time_unit: 1.0}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 20, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 20, mu: 0.2, gamma: 0.01}
    rolling: {k: 2, mu: 0.01, gamma: 0.001}
    torsion: {k: 2, mu: 0.01, gamma: 0.001}
  wall: {same_as: particle}
background_damping: {translation: 0.01, rotation: 0.01}
boundary:
  walls: {box: [0.04, 0.04, 0.04]}
sample:
  generate: {count: 27, radius: {uniform: [0.002, 0.004]}, speed: 0.1, seed: 3}
stages:
  - name: swelling
    duration: 0.5
    growth: {rate: 0.5, until_volume_fraction: 0.4}
  - name: compaction
    duration: 0.2
    walls:
      top: {sinusoid: {amplitude: 0.004, period: 0.4}}
run: {dt: 1.0e-4, record_every: 100, snapshot_every: 5000}
