# The DEM forward model of `fe2dem diagnose`: the thesis's compaction sample (Table 6
# parameters, thesis units, t_u = sqrt(1e-5) s) prepared by automated swelling 2 to the
# stamp pressure p_ref = 6e3 Pa with the preparation friction mu = 0.2. The diagnosis
# sets the box (the mold's cross-section area scaled to diagnosis.box, the test's l0/D)
# and the particle count, runs this preparation once per test, then compacts with the
# fitted k1 and test friction mu (the root values below are the starting guesses), the
# mold wall smooth (wall friction is a candidate mechanism, not part of the baseline).
# run: fe2dem dem inputs/diagnose/compaction_model.yaml --out out/compaction_model
# test: --set sample.generate.count=27 --set boundary.walls.box=[0.04,0.04,0.04] --set stages[0].duration=8
# expect: volume_fraction_final = 0.4450845029 +- 0.0001%
# expect: final.pressure_Pa = -189.0796763 +- 0.0001%
# expect: stress_bottom_max_Pa = 374439.3423 +- 0.0001%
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
run: {dt: 1.0e-4, record_every: 500}
