# Fig. 15 of the thesis (section 4.2.2): swelling 2 to the same relaxed pressure p_ref =
# 6e3 Pa with preparation friction mu = 0.1 ... 0.4, for k1 = 10 and 20 (x 1e5 N/m): lower
# friction gives a denser sample at the same pressure.
#
# run: fe2dem sweep inputs/thesis/sweeps/prep_friction.yaml --out out/prep_friction
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[0].duration=5 --set stages[1].duration=0.5
# expect: cases[0].values.nu0 = 0.399995839 +- 0.0001%
# expect: cases[7].values.nu0 = 0.3832103843 +- 0.0001%
deck: ../prep_swelling2.yaml
grid:
  species.particle.normal.k1: [10, 20]
  species.particle.sliding.mu: [0.1, 0.2, 0.3, 0.4]
collect:
  nu0: stages[-1].volume_fraction
  p0_Pa: stages[-1].mean_wall_stress_Pa
  solid: stages[-1].solid.solid
plot: {file: timeseries.csv, x: time_s, y: volume_fraction}
