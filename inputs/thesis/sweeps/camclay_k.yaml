# Fig. 40 (bottom right) of the thesis: the deviatoric shape K, M = beta = 1. No effect: the uniaxial-strain path is a triaxial-compression path, where g = 1 whatever K.
# One-element uniaxial compaction of inputs/thesis/camclay_one_element.yaml (section 6.4).
#
# run: fe2dem sweep inputs/thesis/sweeps/camclay_k.yaml --out out/camclay_k
# expect: cases[0].values.peak_stress_Pa = 11264012.52 +- 0.0001%
# expect: cases[2].values.peak_stress_Pa = 11264012.52 +- 0.0001%
command: macro
deck: ../camclay_one_element.yaml
grid:
  material.K: [0.8, 0.9, 1.0]
collect:
  peak_stress_Pa: peak_compressive_stress_Pa
  residual_strain: final.eps_vol
plot: {file: curve.csv, x: eps_vol, y: szz, scale_y: -1}
