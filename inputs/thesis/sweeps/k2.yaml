# Fig. 27 of the thesis (section 5.3.3): the reference simulation (k1 = 20e5 N/m, test
# mu = 0.1) with k2* = 100e5 and 200e5 N/m: doubling k2* raises the final stress only
# slightly (thesis: x 1.12) and steepens the unloading. Both cases run at dt = 7e-5 t_u:
# with k2* = 200e5 N/m the Table 6 step (1e-4) exceeds 0.2 x the contact duration of the
# lightest (initial, a = 1 mm) particles.
#
# run: fe2dem sweep inputs/thesis/sweeps/k2.yaml --out out/k2
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[0].duration=5 --set stages[1].duration=2 --set stages[1].walls.top.sinusoid.amplitude=0.011 --set stages[1].walls.top.sinusoid.period=2
# expect: cases[0].values.elastic_recovery = 0.0123472044 +- 0.0001%
# expect: cases[1].values.elastic_recovery = 0.005269557535 +- 0.0001%
deck: ../compaction_swelling2.yaml
set: {run.contact_scatter: false, run.snapshot_every: 0, run.dt: 7.0e-5}
grid:
  species.particle.normal.k2_max: [100, 200]
collect:
  nu0: stages[0].volume_fraction
  stress_bottom_max_Pa: stages[1].compaction.stress_bottom_max_Pa
  elastic_recovery: stages[1].compaction.elastic_recovery
plot: {file: compaction.csv, x: volumetric_strain, y: stress_bottom_Pa}
