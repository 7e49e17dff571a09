# Table 5 of the thesis (section 4.2): the three preparation methods (swelling 1, swelling
# 2, pressure control) for k1 = 10, 20, 30, 40 (x 1e5 N/m), k2 = 100e5 N/m, mu = 0.2: the
# volume fraction nu0 and wall pressure p0 of the prepared sample, and whether it is solid.
#
# run: fe2dem sweep inputs/thesis/sweeps/table5.yaml --out out/table5
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[1].duration=0.5
# expect: cases[0].values.coordination_nonrattler = 4.333333333 +- 0.0001%
# expect: cases[11].values.coordination_nonrattler = 3.755725191 +- 0.0001%
grid:
  deck: [../prep_swelling1.yaml, ../prep_swelling2.yaml, ../prep_pressure_control.yaml]
  species.particle.normal.k1: [10, 20, 30, 40]
labels: {deck: method}
collect:
  nu0: stages[-1].volume_fraction
  p0_Pa: stages[-1].mean_wall_stress_Pa
  energy_ratio: stages[-1].energy_ratio
  coordination_nonrattler: stages[-1].coordination_nonrattler
  solid: stages[-1].solid.solid
plot: {file: timeseries.csv, x: time_s, y: mean_wall_stress_Pa, logy: "true"}
