# Base of the malformed-input corpus (tests/corpus): a small valid macro deck (Cam Clay with
# the thesis's Table 7 hardening in a rigid mold under a tilted platen, 2 x 2 x 2 cells).
title: corpus base
mesh:
  box: {dim: 3, cells: [2, 2, 2], lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}
material:
  model: cam_clay
  E: 1.0e9
  nu: 0.3
  M: 0.6
  beta: 1.0
  K: 1.0
  initial_plastic_strain: 1.0e-5
  hardening:
    measures: engineering_cauchy
    file: hardening.csv
boundary:
  - {name: base, where: {z: min}, displacement: {z: 0}}
  - {name: wall_x, where: {x: both}, displacement: {x: 0}}
  - {name: wall_y, where: {y: both}, displacement: {y: 0}}
  - name: platen
    where: {z: max}
    displacement: {gradient: [[0, 0, 0], [0, 0, 0], [-1.0, 0, -1.0]], scale: {rate: 0.1}}
steps: {end_time: 0.1, dt: 0.05, dt_max: 0.1, output_interval: 0.05}
initial_volume_fraction: 0.5
