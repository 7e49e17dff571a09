# Hydrostatic compression (thesis section 6.2, Fig. 36, Table 7): a swelling-2 sample
# (p_ref = 6e3 Pa, preparation mu = 0.2) with k1 = 30e5 N/m and test friction mu = 0.1 is
# compressed by all six walls moving inward very slowly with the sinusoidal profile of
# period T = 50 t_u (in and back out; 6 mm per wall: eps_vol up to 0.32). Outputs:
# hydrostatic.csv (p vs eps_vol and its plastic part), hardening.csv - the hardening table
# in the form of Table 7 (point, eps_vol_pl, p_c_Pa) for Cam Clay, with the plastic strain
# eps_vol - (p - p0)/K from the unloading bulk modulus K (the thesis took the total strain,
# "the elastic part is negligible"; both are written). Thesis units (t_u = sqrt(1e-5) s).
#
# run: fe2dem dem inputs/thesis/hydrostatic.yaml --out out/hydrostatic
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[0].duration=5 --set stages[1].duration=4 --set stages[1].walls.all.sinusoid.amplitude=0.0033 --set stages[1].walls.all.sinusoid.period=4
# expect: volume_fraction_final = 0.4172535809 +- 0.0001%
# expect: final.pressure_Pa = -166434.9917 +- 0.0001%
# expect: stress_bottom_max_Pa = 12620541.27 +- 0.0001%
units: {system: thesis, time_unit: 3.16227766016838e-3}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 30, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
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
  - name: hydrostatic compression
    duration: 50
    species:
      particle: {sliding: {mu: 0.1}}
      wall: {sliding: {mu: 0.1}}
    walls:
      all: {sinusoid: {amplitude: 0.006, period: 50}}
    analysis: hydrostatic
    hardening_points: 11
run: {dt: 1.0e-4, record_every: 500}
