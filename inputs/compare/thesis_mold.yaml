# The thesis's test path, uniaxial compaction in a rigid mold to eps = 0.2 and back (section
# 4.3, the Abaqus comparison of section 6.4), in several models: the DEM (1331 particles,
# swelling 2 to p_ref = 6e3 Pa, k1 = 30e5 N/m, test friction mu = 0.1: the simulation
# the thesis calibrated Cam Clay on; the reference) and one Cam Clay element with the
# material `fe2dem calibrate` made from that DEM material (500 particles, 3 seeds; also, the
# last row, with the stress probes' beta, K and flow_M:
# data/calibrated/thesis_material_probed_camclay.yaml), with porous elasticity and
# hardening from the 1331-particle hydrostatic test (M = 0.6), and with the thesis's own
# Table 7 material (E = 1e9 Pa, M = 0.6); and FE2, a periodic RVE of
# the same DEM material at every Gauss point (inputs/thesis/fe2_one_element_mold.yaml,
# 100 particles per RVE). docs/compare.md.
#
# run: fe2dem compare inputs/compare/thesis_mold.yaml --out out/compare_mold
# test: --set 'models[4].set=["steps.end_time=0.1"]' --set 'models[0].set=["species.particle.normal.k1=30","stages[1].species.particle.sliding.mu=0.1","stages[1].species.wall.sliding.mu=0.1","run.contact_scatter=false","sample.generate.count=216","boundary.walls.box=[0.055,0.055,0.055]","stages[0].duration=5","stages[1].duration=2","stages[1].walls.top.sinusoid.amplitude=0.011","stages[1].walls.top.sinusoid.period=2"]' --quiet
title: uniaxial compaction in a mold to eps = 0.2 and back
reference: DEM
strains: [0.05, 0.1, 0.15, 0.2]
models:
  - name: DEM
    command: dem
    deck: ../thesis/compaction_swelling2.yaml
    set: ["species.particle.normal.k1=30", "stages[1].species.particle.sliding.mu=0.1",
          "stages[1].species.wall.sliding.mu=0.1", "run.contact_scatter=false"]
    curve: {file: compaction.csv, strain: volumetric_strain, stress: [stress_bottom_Pa, stress_top_Pa]}
  - name: Cam Clay calibrated
    deck: ../thesis/camclay_one_element_calibrated.yaml
    curve: {file: curve.csv, strain: eps_vol, stress: szz, scale: -1}
  - name: Cam Clay porous 1331
    deck: ../thesis/camclay_one_element_porous.yaml
    curve: {file: curve.csv, strain: eps_vol, stress: szz, scale: -1}
  - name: Cam Clay Table 7
    deck: ../thesis/camclay_one_element.yaml
    set: ["material.M=0.6"]
    curve: {file: curve.csv, strain: eps_vol, stress: szz, scale: -1}
  - name: FE2
    deck: ../thesis/fe2_one_element_mold.yaml
    curve: {file: curve.csv, strain: eps_vol, stress: szz, scale: -1}
  - name: Cam Clay probed
    deck: ../thesis/camclay_one_element_calibrated.yaml
    set: ["material={include: ../../data/calibrated/thesis_material_probed_camclay.yaml}"]
    curve: {file: curve.csv, strain: eps_vol, stress: szz, scale: -1}
