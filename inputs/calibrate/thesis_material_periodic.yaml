# The calibration of inputs/calibrate/thesis_material.yaml with its hydrostatic test in a
# periodic cell instead of six walls (inputs/thesis/hydrostatic_periodic.yaml: the same
# material, preparation and stretch; no wall layers), the triaxial tests unchanged (walls,
# 6e3, 6e4, 6e5 Pa): the issue's "periodic cell and, as the thesis did, walls". 500
# particles, seeds 1-3. docs/compare.md compares the two calibrations.
#
# run: fe2dem calibrate inputs/calibrate/thesis_material_periodic.yaml --out out/calibrate_periodic
# test: --set 'hydrostatic.set=["stages[1].hardening_points=11","sample.generate.count=100","boundary.periodic.box=[0.05,0.05,0.05]","stages[0].duration=8","stages[1].duration=4"]' --set 'triaxial.set=["sample.generate.count=216","boundary.walls.box=[0.055,0.055,0.055]","stages[1].duration=0.5","stages[2].duration=2","stages[3].duration=0.5","stages[4].duration=4","stages[4].walls.top.velocity=0.001"]' --set 'seeds.values=[1]' --set 'triaxial.confinements=[0.6]' --quiet
hydrostatic:
  deck: ../thesis/hydrostatic_periodic.yaml
  set: ["stages[1].hardening_points=41"]
triaxial:
  deck: ../thesis/triaxial.yaml
  confinement_keys: ["stages[2].walls.all.servo.stress", "stages[3].walls.all.servo.stress", "stages[4].walls.sides.servo.stress"]
  confinements: [0.06, 0.6, 6]
  set: ["sample.generate.count=500", "boundary.walls.box=[0.0721,0.0721,0.0721]"]
seeds: {key: sample.generate.seed, values: [1, 2, 3]}
nu: 0.3
hardening_points: 11
