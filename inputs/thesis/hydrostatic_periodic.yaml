# The hydrostatic test (thesis section 6.2) in a periodic cell instead of six walls: the
# same material and preparation as inputs/thesis/hydrostatic.yaml (swelling 2 until the
# relaxed packing carries p_ref = 6e3 Pa, friction 0.2; then 0.1), then the cell is
# stretched isotropically in and out along inputs/thesis/hydrostatic_periodic_path.csv
# (lambda down to 0.834 and back: the walls' 6 mm on every side of the calibration's
# 0.0721 m box). No walls, so no wall layers: p is the particles' Love-Weber pressure. 500
# particles in a 0.0721 m cell, the calibration's size;
# inputs/calibrate/thesis_material_periodic.yaml calibrates Cam Clay from it (docs/compare.md).
#
# run: fe2dem dem inputs/thesis/hydrostatic_periodic.yaml --out out/hydrostatic_periodic
# test: --set sample.generate.count=100 --set boundary.periodic.box=[0.05,0.05,0.05] --set stages[0].duration=8 --set stages[1].duration=4
units: {system: thesis, time_unit: 3.16227766016838e-3}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 30, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 20, mu: 0.2, gamma: 0.01}
background_damping: {translation: 0.01, rotation: 0.01}
boundary:
  periodic: {box: [0.0721, 0.0721, 0.0721]}
sample:
  generate: {count: 500, radius: {uniform: [0.001, 0.0045]}, speed: 0.1, seed: 1}
stages:
  - name: swelling to p_ref
    duration: 8
    growth: {rate: 0.1, relaxed_pressure: 0.06}
  - name: hydrostatic compression
    duration: 50
    species:
      particle: {sliding: {mu: 0.1}}
    cell: {F_table: hydrostatic_periodic_path.csv}
    analysis: hydrostatic
    hardening_points: 11
run: {dt: 1.0e-4, record_every: 500}
