# The thesis's one-element mold compaction (inputs/thesis/camclay_one_element.yaml: sides
# confined, bottom fixed, top down to eps = 0.2 and back up as a platen) with the Cam Clay
# that `fe2dem calibrate inputs/calibrate/thesis_material.yaml` made from the DEM material's
# own virtual tests (hydrostatic and triaxial, 500 particles, three seeds): porous
# elasticity, M from the particles' critical state line, the seeds' mean hardening table.
# docs/compare.md compares it with the DEM compaction and with the thesis's Table 7 model.
#
# run: fe2dem macro inputs/thesis/camclay_one_element_calibrated.yaml --out out/camclay_calibrated
title: Cam Clay one-element uniaxial compaction, calibrated from the DEM
mesh:
  box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}
material: {include: ../../data/calibrated/thesis_material_camclay.yaml}
boundary:
  - {name: bottom, where: {z: min}, displacement: {z: 0}}
  - {name: side_x, where: {x: both}, displacement: {x: 0}}
  - {name: side_y, where: {y: both}, displacement: {y: 0}}
  - name: top
    where: {z: max}
    displacement: {z: {table: [[0, 0], [1, -0.02], [2, 0]]}}
    unilateral: true
steps: {end_time: 2, dt: 0.01, dt_max: 0.01, output_interval: 0.1}
