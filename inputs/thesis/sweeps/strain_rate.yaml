# Fig. 31 of the thesis (section 5.4): compaction with k1 = 30e5 N/m, mu = 0.1 at periods
# T = 0.1, 1, 10 and 100 x T_DEM (T_DEM = 10 t_u): the strain rate 12.5 1/s of T_DEM is
# ~1e3 times the experiment's; slower compaction gives lower stresses and converges.
# T = 100 T_DEM is 1e7 steps (about 20 min for 1331 particles on one core).
#
# run: fe2dem sweep inputs/thesis/sweeps/strain_rate.yaml --out out/strain_rate
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[0].duration=5 --set stages[1].walls.top.sinusoid.amplitude=0.011 --set stages[1].duration=1 --set stages[1].walls.top.sinusoid.period=1
# expect: cases[0].values.elastic_recovery = 0.01909830056 +- 0.0001%
# expect: cases[3].values.elastic_recovery = 0.01909830056 +- 0.0001%
deck: ../compaction_swelling2.yaml
set: {species.particle.normal.k1: 30, run.contact_scatter: false, run.snapshot_every: 0, run.record_every: 1000}
grid:
  stages[1].duration,stages[1].walls.top.sinusoid.period: [1, 10, 100, 1000]
labels: {"stages[1].duration,stages[1].walls.top.sinusoid.period": T}
collect:
  stress_bottom_max_Pa: stages[1].compaction.stress_bottom_max_Pa
  stress_bottom_at_region_boundary_Pa: stages[1].compaction.stress_bottom_at_region_boundary_Pa
  elastic_recovery: stages[1].compaction.elastic_recovery
plot: {file: compaction.csv, x: volumetric_strain, y: stress_bottom_Pa, logy: "true"}
