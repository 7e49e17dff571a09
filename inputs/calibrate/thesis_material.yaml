# Cam Clay for the thesis's DEM material (k1 = 30e5 N/m, test friction mu = 0.1, Table 6
# otherwise; sections 6.2-6.3) from its own virtual tests, over three seeds: the
# hydrostatic test (inputs/thesis/hydrostatic.yaml: walls in and out, whose unloading gives
# the porous elasticity) and triaxial tests at the thesis's three confinements
# p_ref = 6e3, 6e4, 6e5 Pa (inputs/thesis/triaxial.yaml, its confinement in the three
# servo keys of sweeps/triaxial_pressures.yaml; thesis units: 1e5 Pa). Samples of 500
# particles in a box scaled with the count (0.1 m for 1331). Outputs: DIR/camclay.yaml (a
# macro deck's `material: {include: ...}`), hardening.csv, critical_state.csv, summary.json.
#
# run: fe2dem calibrate inputs/calibrate/thesis_material.yaml --out out/calibrate
# test: --set 'set=["sample.generate.count=216","boundary.walls.box=[0.055,0.055,0.055]"]' --set 'hydrostatic.set=["stages[0].duration=5","stages[1].duration=4","stages[1].walls.all.sinusoid.amplitude=0.0033","stages[1].walls.all.sinusoid.period=4","stages[1].hardening_points=21"]' --set 'triaxial.set=["stages[1].duration=0.5","stages[2].duration=2","stages[3].duration=0.5","stages[4].duration=4","stages[4].walls.top.velocity=0.001"]' --set 'seeds.values=[1]' --set 'triaxial.confinements=[0.6]' --quiet
hydrostatic:
  deck: ../thesis/hydrostatic.yaml
  set: ["stages[1].hardening_points=41"]
triaxial:
  deck: ../thesis/triaxial.yaml
  confinement_keys: ["stages[2].walls.all.servo.stress", "stages[3].walls.all.servo.stress", "stages[4].walls.sides.servo.stress"]
  confinements: [0.06, 0.6, 6]
seeds: {key: sample.generate.seed, values: [1, 2, 3]}
set: ["sample.generate.count=500", "boundary.walls.box=[0.0721,0.0721,0.0721]"]
nu: 0.3
hardening_points: 11
