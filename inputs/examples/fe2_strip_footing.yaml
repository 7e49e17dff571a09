# FE2 in plane strain (docs/fe2.md, "Adaptive evaluation"): a rough rigid strip footing,
# half of it by symmetry (x = 0), pressed into a layer 0.2 m long and 0.04 m deep of 100
# cells (400 Gauss points, each a periodic DEM RVE of the 100-particle sample) on a
# frictionless base between frictionless end walls. The rest of the surface carries a
# surcharge equal to the sample's own pressure (a cohesionless packing has no strength
# without confinement: with a free surface the layer would fall apart at t = 0), so the
# layer starts at the sample's stress. The footing (half-width 0.04 m) goes down by 1 % of
# the layer's depth in 20 steps; the points under it load, those far from it barely move,
# and with adaptive evaluation (on by default, `adaptive: {strain: 3.0e-4}`) those answer by
# the linearisation of their last DEM evaluation (curve.csv: linearised_fraction per step,
# fields.xmf: per cell; footing_fy: the reaction, N/m).
#
# run: fe2dem macro inputs/examples/fe2_strip_footing.yaml --out out/fe2_footing
# test: --set mesh.box.cells=[5,1] --set steps.end_time=0.1
# expect: steps.accepted = 2 +- 0
title: FE2 strip footing on a confined layer
mesh:
  box: {dim: 2, cells: [25, 4], lower: [0, 0], upper: [0.2, 0.04]}
material:
  model: dem_rve
  deck: ../rve/sample.yaml
  set: ["sample.generate.count=100", "boundary.periodic.box=[0.032,0.032,0.032]"]
  tangent: condensed
boundary:
  - {name: base, where: {y: min}, displacement: {y: 0}}
  - {name: ends, where: {x: both}, displacement: {x: 0}}
  - name: footing
    where: {y: max, within: {x: [0, 0.04]}}
    displacement:
      x: 0
      y: {table: [[0, 0], [1, -4.0e-4]]}
  # The 100-particle sample's pressure (fe2dem dem inputs/rve/sample.yaml at count 100).
  - name: surface
    where: {y: max, within: {x: [0.04, 0.2]}}
    traction: {y: -791647.68}
steps: {end_time: 1, dt: 0.05, dt_max: 0.05}
