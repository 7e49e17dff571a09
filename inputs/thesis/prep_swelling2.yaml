# Preparation "swelling 2" (thesis section 4.2.2, Figs. 15-16, Table 5), automated: the
# particles grow to the volume fraction at which the relaxed wall pressure is p_ref =
# 6e3 Pa (eq. 5). Instead of the thesis's hand scan over target volume fractions, the
# first stage searches that volume fraction (bracketing from 0.40 in steps of 0.02, then
# regula falsi on log p; each trial grows to nu and relaxes for the rest of the stage,
# the growth path shared) and then runs growth to it and relaxation, recorded; a further
# relaxation shows the state is at rest. Table 6 parameters, k1 = 20, mu = 0.2
# (preparation friction), thesis units (t_u = sqrt(1e-5) s, stress unit 1e5 Pa: p_ref =
# 0.06). The final state (final.h5) is a prepared sample.
#
# run: fe2dem dem inputs/thesis/prep_swelling2.yaml --out out/prep_swelling2
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[0].duration=5 --set stages[1].duration=0.5
# expect: volume_fraction_final = 0.4091591273 +- 0.0001%
# expect: final.pressure_Pa = 2028.961947 +- 0.0001%
# expect: stress_bottom_max_Pa = 453572.4994 +- 0.0001%
units: {system: thesis, time_unit: 3.16227766016838e-3}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 20, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 20, mu: 0.2, gamma: 0.01}
  wall: {same_as: particle}
background_damping: {translation: 0.01, rotation: 0.01}
boundary:
  walls: {box: [0.1, 0.1, 0.1]}
sample:
  generate: {count: 1331, radius: {uniform: [0.001, 0.0045]}, speed: 0.1, seed: 1}
stages:
  - name: swelling to p_ref
    duration: 8
    growth: {rate: 0.1, relaxed_pressure: 0.06}
  - name: relaxation
    duration: 2
run: {dt: 1.0e-4, record_every: 500}
