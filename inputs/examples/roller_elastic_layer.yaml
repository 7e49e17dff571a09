# A towed drum (R = 0.6 m, 25 kN/m, Coulomb friction 0.5) rolls back and forth over an
# elastic layer (E = 100 MPa, 50 mm on a rigid base) and is lifted off: the load is ramped on
# over t in [0, 0.05], the drum rolls from x = 0.1 to 0.2 m and back (t in [0.05, 0.25]) and
# the load comes off over [0.25, 0.3]. An elastic layer keeps no residual strain, the drum
# rolls without slip (angle = -(x - x0) / R), without torque and without rolling
# resistance, and its sinkage is the same all along the path (docs/roller.md).
#
# run: fe2dem macro inputs/examples/roller_elastic_layer.yaml --out out/roller_elastic
# test: --set drum.path.passes=1 --set drum.path.to=0.15 --set steps.end_time=0.15
# expect: final.p_Pa = 0 +- 0.01
# expect: final.drum.nodes_in_contact = 0 +- 0
title: Towed drum rolling over an elastic layer
mesh:
  layer: {dim: 2, cells: [120, 8], lower: [0, 0], upper: [0.3, 0.05], grading: 0.5}
material: {model: elastic, E: 1.0e8, nu: 0.3}
boundary:
  - {name: base, where: {y: min}, displacement: {x: 0, y: 0}}
  - {name: ends, where: {x: both}, displacement: {x: 0}}
drum:
  radius: 0.6
  path: {from: 0.1, to: 0.2, passes: 2, speed: 1.0, start: 0.05}
  line_load: 25.0e3
  unload: true
  friction: 0.5
  rotation: towed
steps: {end_time: 0.3, dt: 0.005}
