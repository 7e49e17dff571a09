# A generator model for `fe2dem synthesize` that differs in form from the diagnosis's
# forward model (compaction_model.yaml): twice its background damping, a slower
# swelling, and a tangential spring 1.5 times stiffer. Data made with it test a diagnosis on a model
# it was not tuned on (docs/diagnose.md).
# run: fe2dem dem inputs/diagnose/generator_model.yaml --out out/generator_model
# test: --set sample.generate.count=27 --set boundary.walls.box=[0.04,0.04,0.04]
units: {system: thesis, time_unit: 3.16227766016838e-3}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 20, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 30, mu: 0.1, gamma: 0.01}
  wall: {same_as: particle, sliding: {mu: 0.0}}
background_damping: {translation: 0.02, rotation: 0.02}
boundary:
  walls: {box: [0.05, 0.05, 0.05]}
sample:
  generate: {count: 216, radius: {uniform: [0.001, 0.0045]}, speed: 0.1, seed: 1}
stages:
  - name: swelling to p_ref
    duration: 10
    growth: {rate: 0.08, relaxed_pressure: 0.06}
    species:
      particle: {sliding: {mu: 0.2}}
run: {dt: 1.0e-4, record_every: 500}
