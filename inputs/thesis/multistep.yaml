# Multi-step compaction (thesis section 5.5, Figs. 32-34): after swelling 2 (p_ref = 6e3
# Pa, mu = 0.2), the top wall compacts in 10 increments - each a full down-and-up cycle of
# the sinusoid with period T = 10 t_u and amplitude 0.002 m x the increment number, up to
# 0.02 m - with k1 = 30e5 N/m and mu = 0.1. The thesis compares it with one ordinary
# compaction at T = 100 t_u (sweeps/strain_rate.yaml holds that case). Outputs:
# compaction_stepN.csv per increment and the per-step results in summary.json.
# Thesis units (t_u = sqrt(1e-5) s).
#
# run: fe2dem dem inputs/thesis/multistep.yaml --out out/multistep
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[0].duration=5 --set stages[1].duration=0.5 --set stages[1].walls.top.sinusoid.period=0.5 --set stages[2].duration=0.5 --set stages[2].walls.top.sinusoid.period=0.5 --set stages[3].duration=0.5 --set stages[3].walls.top.sinusoid.period=0.5 --set stages[4].duration=0.5 --set stages[4].walls.top.sinusoid.period=0.5 --set stages[5].duration=0.5 --set stages[5].walls.top.sinusoid.period=0.5 --set stages[6].duration=0.5 --set stages[6].walls.top.sinusoid.period=0.5 --set stages[7].duration=0.5 --set stages[7].walls.top.sinusoid.period=0.5 --set stages[8].duration=0.5 --set stages[8].walls.top.sinusoid.period=0.5 --set stages[9].duration=0.5 --set stages[9].walls.top.sinusoid.period=0.5 --set stages[10].duration=0.5 --set stages[10].walls.top.sinusoid.period=0.5
# expect: volume_fraction_final = 0.4172535809 +- 0.0001%
# expect: final.pressure_Pa = 129129.8801 +- 0.0001%
# expect: stress_bottom_max_Pa = 23174498.67 +- 0.0001%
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
  - name: step1
    duration: 10
    species: {particle: {sliding: {mu: 0.1}}, wall: {sliding: {mu: 0.1}}}
    walls: {top: {sinusoid: {amplitude: 0.002, period: 10}}}
    analysis: compaction
  - name: step2
    duration: 10
    species: {particle: {sliding: {mu: 0.1}}, wall: {sliding: {mu: 0.1}}}
    walls: {top: {sinusoid: {amplitude: 0.004, period: 10}}}
    analysis: compaction
  - name: step3
    duration: 10
    species: {particle: {sliding: {mu: 0.1}}, wall: {sliding: {mu: 0.1}}}
    walls: {top: {sinusoid: {amplitude: 0.006, period: 10}}}
    analysis: compaction
  - name: step4
    duration: 10
    species: {particle: {sliding: {mu: 0.1}}, wall: {sliding: {mu: 0.1}}}
    walls: {top: {sinusoid: {amplitude: 0.008, period: 10}}}
    analysis: compaction
  - name: step5
    duration: 10
    species: {particle: {sliding: {mu: 0.1}}, wall: {sliding: {mu: 0.1}}}
    walls: {top: {sinusoid: {amplitude: 0.01, period: 10}}}
    analysis: compaction
  - name: step6
    duration: 10
    species: {particle: {sliding: {mu: 0.1}}, wall: {sliding: {mu: 0.1}}}
    walls: {top: {sinusoid: {amplitude: 0.012, period: 10}}}
    analysis: compaction
  - name: step7
    duration: 10
    species: {particle: {sliding: {mu: 0.1}}, wall: {sliding: {mu: 0.1}}}
    walls: {top: {sinusoid: {amplitude: 0.014, period: 10}}}
    analysis: compaction
  - name: step8
    duration: 10
    species: {particle: {sliding: {mu: 0.1}}, wall: {sliding: {mu: 0.1}}}
    walls: {top: {sinusoid: {amplitude: 0.016, period: 10}}}
    analysis: compaction
  - name: step9
    duration: 10
    species: {particle: {sliding: {mu: 0.1}}, wall: {sliding: {mu: 0.1}}}
    walls: {top: {sinusoid: {amplitude: 0.018, period: 10}}}
    analysis: compaction
  - name: step10
    duration: 10
    species: {particle: {sliding: {mu: 0.1}}, wall: {sliding: {mu: 0.1}}}
    walls: {top: {sinusoid: {amplitude: 0.02, period: 10}}}
    analysis: compaction
run: {dt: 1.0e-4, record_every: 200}
