# Fig. 42 of the thesis: the elastic modulus E, M = beta = K = 1. E sets the unloading slope (the confined modulus E (1 - nu)/((1 + nu)(1 - 2 nu))) and with it the residual strain; it also changes the loading curve (part of every increment is elastic).
# One-element uniaxial compaction of inputs/thesis/camclay_one_element.yaml (section 6.4).
#
# run: fe2dem sweep inputs/thesis/sweeps/camclay_e.yaml --out out/camclay_e
# expect: cases[0].values.peak_stress_Pa = 9541732.883 +- 0.0001%
# expect: cases[3].values.peak_stress_Pa = 12167592.05 +- 0.0001%
command: macro
deck: ../camclay_one_element.yaml
grid:
  material.E: [3.0e8, 1.0e9, 3.0e9, 1.0e10]
collect:
  peak_stress_Pa: peak_compressive_stress_Pa
  residual_strain: final.eps_vol
plot: {file: curve.csv, x: eps_vol, y: szz, scale_y: -1}
