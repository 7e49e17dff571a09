# Figs. 37-39 of the thesis (section 6.3): triaxial tests on samples prepared by pressure
# control at p_ref = 6e3, 6e4 and 6e5 Pa (0.06, 0.6, 6 in thesis units), sides held at
# p_ref: M = q/p at the critical state (thesis eq. 42: M ~ 0.6), with the Coulomb limit of
# the test on f_n + kc delta (Luding's adhesive friction, the default) and on the repulsive
# normal force alone.
#
# run: fe2dem sweep inputs/thesis/sweeps/triaxial_pressures.yaml --out out/triaxial_pressures
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[1].duration=0.5 --set stages[2].duration=2 --set stages[3].duration=0.5 --set stages[4].duration=4 --set stages[4].walls.top.velocity=0.001
# expect: cases[0].values.M_critical_state = 1.984655795 +- 0.0001%
# expect: cases[5].values.M_critical_state = 0.3132841391 +- 0.0001%
deck: ../triaxial.yaml
grid:
  stages[2].walls.all.servo.stress,stages[3].walls.all.servo.stress,stages[4].walls.sides.servo.stress: [0.06, 0.6, 6]
  stages[4].species.particle.coulomb_limit,stages[4].species.wall.coulomb_limit: [with_adhesion, repulsive]
labels:
  "stages[2].walls.all.servo.stress,stages[3].walls.all.servo.stress,stages[4].walls.sides.servo.stress": p_ref
  "stages[4].species.particle.coulomb_limit,stages[4].species.wall.coulomb_limit": coulomb
collect:
  nu0: stages[3].volume_fraction
  M_critical_state: stages[4].triaxial.M_critical_state
  M_love_weber: stages[4].triaxial.M_critical_state_love_weber
  top_over_bottom: stages[4].triaxial.stress_top_over_bottom_critical_state
  M_std: stages[4].triaxial.M_critical_state_std
  q_over_p_peak: stages[4].triaxial.q_over_p_peak
  sigma_3_relative_std: stages[4].triaxial.sigma_3_critical_state_relative_std
plot: {file: triaxial.csv, x: axial_strain, y: q_over_p}
