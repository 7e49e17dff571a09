# The diagnosis's model deck (inputs/diagnose/compaction_model.yaml) with a second stage
# that holds the swelled sample at the stamp pressure p_ref = 6e3 Pa with servo-driven walls
# (thesis 4.2.3's last stage), for bench/diagnose/noise_size (MODEL=...): does a sample that
# carries the stamp pressure at the end of its preparation scatter less from packing to
# packing? docs/diagnose.md "Model noise" gives the answer (it does not, at 64 and 100
# particles per box). A sample swelled to a test's stated nu0 runs the first stage only.
units: {system: thesis, time_unit: 3.16227766016838e-3}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 20, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 20, mu: 0.1, gamma: 0.01}
  wall: {same_as: particle, sliding: {mu: 0.0}}
background_damping: {translation: 0.01, rotation: 0.01}
boundary:
  walls: {box: [0.05, 0.05, 0.05]}
sample:
  generate: {count: 216, radius: {uniform: [0.001, 0.0045]}, speed: 0.1, seed: 1}
stages:
  - name: swelling to p_ref
    duration: 8
    growth: {rate: 0.1, relaxed_pressure: 0.06}
    species:
      particle: {sliding: {mu: 0.2}}
  - name: hold at p_ref
    duration: 2
    walls:
      all: {servo: {stress: 0.06, rate: 0.005}}
    species:
      particle: {sliding: {mu: 0.2}}
run: {dt: 1.0e-4, record_every: 500}
