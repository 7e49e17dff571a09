# Figs. 22 and 26 of the thesis (sections 4.3.2, 5.3): uniaxial compaction after swelling
# 2 (preparation mu = 0.2) for k1 = 10 ... 40 (x 1e5 N/m) and test friction mu = 0.1 ...
# 0.4: bottom-wall stress against volumetric strain, elastic recovery, top vs bottom.
#
# run: fe2dem sweep inputs/thesis/sweeps/compaction_k1_mu.yaml --out out/compaction_k1_mu
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[0].duration=5 --set stages[1].duration=2 --set stages[1].walls.top.sinusoid.amplitude=0.011 --set stages[1].walls.top.sinusoid.period=2
# expect: cases[0].values.com_z_excess_at_max_m = 0.0001166250384 +- 0.0001%
# expect: cases[15].values.com_z_excess_at_max_m = 0.0002952028479 +- 0.0001%
deck: ../compaction_swelling2.yaml
set: {run.contact_scatter: false, run.snapshot_every: 0}
grid:
  species.particle.normal.k1: [10, 20, 30, 40]
  stages[1].species.particle.sliding.mu,stages[1].species.wall.sliding.mu: [0.1, 0.2, 0.3, 0.4]
labels: {"stages[1].species.particle.sliding.mu,stages[1].species.wall.sliding.mu": mu}
collect:
  nu0: stages[0].volume_fraction
  stress_bottom_max_Pa: stages[1].compaction.stress_bottom_max_Pa
  stress_bottom_at_region_boundary_Pa: stages[1].compaction.stress_bottom_at_region_boundary_Pa
  soft_region_secant_Pa: stages[1].compaction.soft_region_secant_modulus_Pa
  stiff_region_secant_Pa: stages[1].compaction.stiff_region_secant_modulus_Pa
  elastic_recovery: stages[1].compaction.elastic_recovery
  com_z_excess_at_max_m: stages[1].compaction.com_z_excess_at_max_m
  compaction_top_half: stages[1].compaction.compaction_top_half_at_max
  compaction_bottom_half: stages[1].compaction.compaction_bottom_half_at_max
plot: {file: compaction.csv, x: volumetric_strain, y: stress_bottom_Pa, logy: "true"}
