# A drained triaxial test at the confinement 6e5 Pa (thesis section 6.3, its highest), axial
# strain to 0.2, in four models: the DEM test itself (inputs/thesis/triaxial.yaml: walls,
# pressure-control preparation to 6e5 Pa, sides servo-held, test friction mu = 0.1; 500
# particles in a 0.0721 m box, the size `fe2dem calibrate` used; the reference), one Cam
# Clay element on the same path (inputs/thesis/camclay_one_element_triaxial.yaml, consolidated
# at the confinement) with the material calibrated from that DEM material and with the
# thesis's Table 7 (M = 0.6), and
# FE2: every Gauss point of the element a periodic RVE of the same DEM material (k1 = 30e5
# N/m, radii in [1, 4.5] mm, preparation friction 0.2, test friction 0.1) prepared by
# pressure control to 6e5 Pa, jammed by a 1 % isotropic compaction and settled at the
# confinement (inputs/rve/sample.yaml with the overrides below), 100 particles, 40 steps.
# Such a packing creeps at a fixed cell (docs/fe2.md, "The hold"): its holds are capped at
# 5000 steps and Newton takes its stress as known to 3e-3 (at the default 3e-4 a step
# needed 25 iterations). The curve is q = sigma_1 - sigma_3 against the axial strain.
# docs/compare.md.
#
# run: fe2dem compare inputs/compare/drained_triaxial.yaml --out out/compare_triaxial
# test: --set 'models[0].set=["stages[2].walls.all.servo.stress=6","stages[3].walls.all.servo.stress=6","stages[4].walls.sides.servo.stress=6","sample.generate.count=216","boundary.walls.box=[0.055,0.055,0.055]","stages[1].duration=0.5","stages[2].duration=2","stages[3].duration=0.5","stages[4].duration=4","stages[4].walls.top.velocity=0.001"]' --set 'models[3].set[3]=steps.end_time=0.05' --quiet
title: drained triaxial compression at 6e5 Pa
reference: DEM
strains: [0.01, 0.02, 0.05, 0.1, 0.2]
models:
  - name: DEM
    command: dem
    deck: ../thesis/triaxial.yaml
    set: ["stages[2].walls.all.servo.stress=6", "stages[3].walls.all.servo.stress=6",
          "stages[4].walls.sides.servo.stress=6", "sample.generate.count=500",
          "boundary.walls.box=[0.0721,0.0721,0.0721]", "run.contact_scatter=false"]
    curve: {file: triaxial.csv, strain: axial_strain, stress: q_Pa}
  - name: Cam Clay calibrated
    deck: ../thesis/camclay_one_element_triaxial.yaml
    set: ["material={include: ../../data/calibrated/thesis_material_camclay.yaml, set: [initial_yield_pressure=6.0e5]}"]
    curve: {file: curve.csv, strain: top_uz, strain_scale: -10, stress: q}
  - name: Cam Clay Table 7
    deck: ../thesis/camclay_one_element_triaxial.yaml
    curve: {file: curve.csv, strain: top_uz, strain_scale: -10, stress: q}
  - name: FE2
    deck: ../examples/fe2_one_element_triaxial.yaml
    set: ['material.set=["species.particle.normal.k1=30", "sample.generate.radius={uniform: [0.001, 0.0045]}",
          "sample.generate.count=100", "boundary.periodic.box=[0.05,0.05,0.05]", "stages[1].cell.pressure=6",
          "stages[2].cell.pressure=6", "stages[4].cell.pressure=6", "species.particle.sliding.mu=0.1",
          "stages[0].species={particle: {sliding: {mu: 0.2}}}", "stages[1].species={particle: {sliding: {mu: 0.2}}}",
          "stages[2].species={particle: {sliding: {mu: 0.2}}}"]',
          "boundary[3].traction.x=-6e5", "boundary[4].traction.y=-6e5", "steps.end_time=2", "steps.dt=0.05",
          "initial_volume_fraction=0.6", "material.hold.max_steps=5000", "material.hold.stress_resolution=3e-3"]
    curve: {file: curve.csv, strain: top_uz, strain_scale: -10, stress: q}
