# Preparation "swelling 1" (thesis section 4.2.1, Fig. 14, Table 5): 1331 particles on a
# lattice (nu0 = 0.161) with random velocities grow as a = a0 exp(g_r t) until nu = 0.5,
# then relax; total time 8 t_u. Table 6 parameters, k1 = 20 (k1/k2 = 0.2), mu = 0.2, in the
# thesis's units (t_u = sqrt(1e-5) s; stresses x 1e5 Pa, stiffnesses x 1e5 N/m). The
# final state (final.h5) is a prepared sample for `sample: {from: ...}`.
#
# run: fe2dem dem inputs/thesis/prep_swelling1.yaml --out out/prep_swelling1
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[1].duration=0.5
# expect: volume_fraction_final = 0.5000080232 +- 0.0001%
# expect: final.pressure_Pa = 2084313.036 +- 0.0001%
# expect: stress_bottom_max_Pa = 2132899.038 +- 0.0001%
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
  - name: swelling
    duration: 4
    growth: {rate: 0.1, until_volume_fraction: 0.5}
  - name: relaxation
    duration: 4
run: {dt: 1.0e-4, record_every: 500}
