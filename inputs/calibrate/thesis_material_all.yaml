# Cam Clay for the thesis's DEM material from all of its virtual tests in one run: the
# hydrostatic test with walls, as the thesis did (inputs/thesis/hydrostatic.yaml: its
# material, camclay.yaml) and in a periodic cell (inputs/thesis/hydrostatic_periodic.yaml:
# no wall layers, camclay_periodic.yaml), triaxial tests at 6e3, 6e4 and 6e5 Pa
# (inputs/thesis/triaxial.yaml), and stress probes of the material's periodic RVE
# (inputs/rve/probe_yield.yaml: consolidated to 2.4e6 Pa, unloaded to 1.2e6 Pa, then loaded
# towards each target (p, q) in 10 steps): isotropic, two compression directions on the wet
# side and one in triaxial extension, whose yield points give beta and K, and the plastic
# flow past them flow_M, to both materials (docs/compare.md, "Yield points"; the walled
# material is data/calibrated/thesis_material_probed_camclay.yaml). 500 particles, seeds 1-3
# of every sample.
#
# run: fe2dem calibrate inputs/calibrate/thesis_material_all.yaml --out out/calibrate_all
# test: --set 'hydrostatic[0].set=["sample.generate.count=216","boundary.walls.box=[0.055,0.055,0.055]","stages[0].duration=5","stages[1].duration=4","stages[1].walls.all.sinusoid.amplitude=0.0033","stages[1].walls.all.sinusoid.period=4","stages[1].hardening_points=21"]' --set 'hydrostatic[1].set=["stages[1].hardening_points=11","sample.generate.count=100","boundary.periodic.box=[0.05,0.05,0.05]","stages[0].duration=8","stages[1].duration=4"]' --set 'set=[]' --set 'triaxial.set=["sample.generate.count=216","boundary.walls.box=[0.055,0.055,0.055]","stages[1].duration=0.5","stages[2].duration=2","stages[3].duration=0.5","stages[4].duration=4","stages[4].walls.top.velocity=0.001"]' --set 'seeds.values=[1]' --set 'triaxial.confinements=[6]' --set 'yield_points.set=["rve.set=[\"sample.generate.seed=1\",\"sample.generate.count=100\",\"boundary.periodic.box=[0.05,0.05,0.05]\",\"stages[0].duration=1\",\"stages[1].duration=0.5\",\"stages[2].duration=0.5\",\"stages[3].duration=1\",\"stages[4].duration=1\"]","rve.inertial_number=0.1","rve.hold.max_steps=1000","path[0].pressure=9.0e5","path[0].steps=1","path[1].pressure=7.0e5","path[2].steps=2"]' --set 'yield_points.targets=[[1.0e6, 0], [8.0e5, 2.0e5]]' --quiet
hydrostatic:
  - name: walls
    deck: ../thesis/hydrostatic.yaml
    set: ["stages[1].hardening_points=41", "boundary.walls.box=[0.0721,0.0721,0.0721]"]
  - name: periodic
    deck: ../thesis/hydrostatic_periodic.yaml
    set: ["stages[1].hardening_points=41"]
triaxial:
  deck: ../thesis/triaxial.yaml
  confinement_keys: ["stages[2].walls.all.servo.stress", "stages[3].walls.all.servo.stress", "stages[4].walls.sides.servo.stress"]
  confinements: [0.06, 0.6, 6]
  set: ["boundary.walls.box=[0.0721,0.0721,0.0721]"]
yield_points:
  deck: ../rve/probe_yield.yaml
  seed_override: "rve.set[0]=sample.generate.seed={seed}"
  segment: 3
  targets: [[3.0e6, 0], [2.4e6, 6.0e5], [1.9e6, 9.5e5], [1.9e6, -7.0e5]]  # (p, q), Pa
  preconsolidation: 2.4e6  # the deck consolidates to it before unloading
seeds: {key: sample.generate.seed, values: [1, 2, 3]}
set: ["sample.generate.count=500"]
nu: 0.3
hardening_points: 11
