# Fig. 40 (bottom left) of the thesis: the wet-side shape parameter beta, M = K = 1. A lower beta gives higher stresses (a = p_c/(1 + beta) is larger at the same p_c).
# One-element uniaxial compaction of inputs/thesis/camclay_one_element.yaml (section 6.4).
#
# run: fe2dem sweep inputs/thesis/sweeps/camclay_beta.yaml --out out/camclay_beta
# expect: cases[0].values.peak_stress_Pa = 12558602.56 +- 0.0001%
# expect: cases[3].values.peak_stress_Pa = 10777821.93 +- 0.0001%
command: macro
deck: ../camclay_one_element.yaml
grid:
  material.beta: [0.5, 0.75, 1.0, 1.5]
collect:
  peak_stress_Pa: peak_compressive_stress_Pa
  residual_strain: final.eps_vol
plot: {file: curve.csv, x: eps_vol, y: szz, scale_y: -1}
