# Cam Clay for the thesis's DEM material with its yield surface's shape: the tests of
# inputs/calibrate/thesis_material.yaml (the walled hydrostatic test, triaxial tests at
# 6e3, 6e4 and 6e5 Pa) and stress probes of the material's periodic RVE
# (inputs/rve/probe_yield.yaml: 500 particles, consolidated to 2.4e6 Pa, unloaded to
# 1.2e6 Pa, then loaded towards each target (p, q) in 10 steps): isotropic, two compression
# directions on the wet side and one in triaxial extension, whose yield points give beta and
# K (docs/compare.md, "Yield points"). Seeds 1-3 of both samples.
#
# run: fe2dem calibrate inputs/calibrate/thesis_material_yield.yaml --out out/calibrate_yield
# test: --set 'set=["sample.generate.count=216","boundary.walls.box=[0.055,0.055,0.055]"]' --set 'hydrostatic.set=["stages[0].duration=5","stages[1].duration=4","stages[1].walls.all.sinusoid.amplitude=0.0033","stages[1].walls.all.sinusoid.period=4","stages[1].hardening_points=21"]' --set 'triaxial.set=["stages[1].duration=0.5","stages[2].duration=2","stages[3].duration=0.5","stages[4].duration=4","stages[4].walls.top.velocity=0.001"]' --set 'seeds.values=[1]' --set 'triaxial.confinements=[6]' --set 'yield_points.set=["rve.set=[\"sample.generate.seed=1\",\"sample.generate.count=100\",\"boundary.periodic.box=[0.05,0.05,0.05]\",\"stages[0].duration=1\",\"stages[1].duration=0.5\",\"stages[2].duration=0.5\",\"stages[3].duration=1\",\"stages[4].duration=1\"]","path[0].steps=1","path[2].steps=2"]' --set 'yield_points.targets=[[3.0e6, 0], [1.9e6, 9.5e5]]' --quiet
hydrostatic:
  deck: ../thesis/hydrostatic.yaml
  set: ["stages[1].hardening_points=41"]
triaxial:
  deck: ../thesis/triaxial.yaml
  confinement_keys: ["stages[2].walls.all.servo.stress", "stages[3].walls.all.servo.stress", "stages[4].walls.sides.servo.stress"]
  confinements: [0.06, 0.6, 6]
yield_points:
  deck: ../rve/probe_yield.yaml
  seed_override: "rve.set[0]=sample.generate.seed={seed}"
  segment: 3
  targets: [[3.0e6, 0], [2.4e6, 6.0e5], [1.9e6, 9.5e5], [1.9e6, -7.0e5]]  # (p, q), Pa
seeds: {key: sample.generate.seed, values: [1, 2, 3]}
set: ["sample.generate.count=500", "boundary.walls.box=[0.0721,0.0721,0.0721]"]
nu: 0.3
hardening_points: 11
