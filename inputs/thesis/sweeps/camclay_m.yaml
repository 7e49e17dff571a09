# Fig. 40 (top right) and Fig. 41 of the thesis: the slope M of the critical state line, beta = K = 1. A higher M gives higher stresses (the surface is taller at equal p); M = 0.6 is the value of the DEM triaxial tests.
# One-element uniaxial compaction of inputs/thesis/camclay_one_element.yaml (section 6.4).
#
# run: fe2dem sweep inputs/thesis/sweeps/camclay_m.yaml --out out/camclay_m
# expect: cases[0].values.peak_stress_Pa = 10577095.73 +- 0.0001%
# expect: cases[4].values.peak_stress_Pa = 12168344.34 +- 0.0001%
command: macro
deck: ../camclay_one_element.yaml
grid:
  material.M: [0.6, 0.8, 1.0, 1.2, 1.4]
collect:
  peak_stress_Pa: peak_compressive_stress_Pa
  residual_strain: final.eps_vol
plot: {file: curve.csv, x: eps_vol, y: szz, scale_y: -1}
