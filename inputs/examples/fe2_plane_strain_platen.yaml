# FE2 in plane strain (docs/fe2.md, "Adaptive evaluation"): a 0.1 m x 0.04 m layer of 40
# cells (160 Gauss points, each a periodic DEM RVE of the 100-particle sample) on a
# frictionless base between frictionless end walls, compacted by a rough platen that tilts
# as it goes down: u = s(t) G X, 0.5 % of the thickness at x = 0 to 1 % at x = 0.1 m, in 20
# steps. The compaction is not homogeneous, so the Gauss points' increments differ; with
# adaptive evaluation (on by default, `adaptive: {strain: 3.0e-4}`; 0 turns it off) the
# points whose increment since their last DEM evaluation is small answer by its
# linearisation (curve.csv: linearised_fraction per step; fields.xmf: per cell).
#
# run: fe2dem macro inputs/examples/fe2_plane_strain_platen.yaml --out out/fe2_platen
# test: --set mesh.box.cells=[2,1] --set steps.end_time=0.1
# expect: steps.accepted = 2 +- 0
# expect: peak_compressive_stress_Pa = 923915.6183 +- 0.0001%
# expect: final.p_Pa = 856130.4493 +- 0.0001%
title: FE2 plane-strain layer under a tilting rough platen
mesh:
  box: {dim: 2, cells: [10, 4], lower: [0, 0], upper: [0.1, 0.04]}
material:
  model: dem_rve
  deck: ../rve/sample.yaml
  set: ["sample.generate.count=100", "boundary.periodic.box=[0.032,0.032,0.032]"]
  tangent: condensed
boundary:
  - {name: base, where: {y: min}, displacement: {y: 0}}
  - {name: ends, where: {x: both}, displacement: {x: 0}}
  - name: platen
    where: {y: max}
    displacement:
      gradient: [[0, 0, 0], [-0.1, -0.25, 0], [0, 0, 0]]
      scale: {table: [[0, 0], [1, 0.02]]}
steps: {end_time: 1, dt: 0.05, dt_max: 0.05}
