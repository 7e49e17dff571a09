# Preparation by swelling (thesis section 4.2.1) followed by one uniaxial compaction
# cycle of the top wall (section 4.3) on the thesis's 1331-particle open-asphalt sample,
# Table 6 parameters with k1/k2 = 0.2 and mu = 0.2, in the thesis's non-dimensional units
# (t_u = sqrt(1e-5) s, x_u = 1 m, m_u = 1 kg); every output is dimensional (SI).
#
# run: fe2dem dem inputs/thesis/swelling_compaction_1331.yaml --out out/swelling_compaction
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[1].duration=0.5 --set stages[2].duration=2 --set stages[2].walls.top.sinusoid.amplitude=0.011 --set stages[2].walls.top.sinusoid.period=2
# expect: volume_fraction_final = 0.5000080232 +- 0.0001%
# expect: final.pressure_Pa = -194421.4942 +- 0.0001%
# expect: stress_bottom_max_Pa = 16470534.18 +- 0.0001%
#
# Stages: swelling (exponential growth a = a0 exp(g_r t) from nu ~ 0.16 until nu = 0.5),
# relaxation, then the top wall goes down by 0.02 m (eps_vol = 0.2) and back up with the
# sinusoidal profile of period T = 10 t_u; bottom and side walls are fixed.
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
    duration: 4.5
    growth: {rate: 0.1, until_volume_fraction: 0.5}
  - name: relaxation
    duration: 2
  - name: compaction
    duration: 10
    walls:
      top: {sinusoid: {amplitude: 0.02, period: 10}}
    analysis: compaction
run: {dt: 1.0e-4, record_every: 500, snapshot_every: 20000, contact_scatter: true}
