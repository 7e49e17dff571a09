# Uniaxial compaction after swelling 2 (thesis sections 4.3.2 and 5.3, Figs. 22-23, 26,
# 28): the sample is prepared by automated swelling 2 to the relaxed wall pressure p_ref =
# 6e3 Pa with the preparation friction mu = 0.2, then compacted with the test friction
# (here mu = 0.1: the thesis's reference simulation k1 = 20e5 N/m, mu = 0.1): the top wall
# goes down by 0.02 m and back up with the sinusoidal profile of period T = 10 t_u, bottom
# and side walls fixed. Table 6 parameters, thesis units (t_u = sqrt(1e-5) s; stress unit
# 1e5 Pa). Outputs: compaction.csv (bottom/top stress vs eps_vol, centre of mass, half-box
# volume fractions), the stage's "compaction" results in summary.json, contact scatter.
#
# run: fe2dem dem inputs/thesis/compaction_swelling2.yaml --out out/compaction_swelling2
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[0].duration=5 --set stages[1].duration=2 --set stages[1].walls.top.sinusoid.amplitude=0.011 --set stages[1].walls.top.sinusoid.period=2
# expect: volume_fraction_final = 0.4091591273 +- 0.0001%
# expect: final.pressure_Pa = 13208.49004 +- 0.0001%
# expect: stress_bottom_max_Pa = 2484254.544 +- 0.0001%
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
  - name: compaction
    duration: 10
    species:
      particle: {sliding: {mu: 0.1}}
      wall: {sliding: {mu: 0.1}}
    walls:
      top: {sinusoid: {amplitude: 0.02, period: 10}}
    analysis: compaction
run: {dt: 1.0e-4, record_every: 200, snapshot_every: 20000, contact_scatter: true}
