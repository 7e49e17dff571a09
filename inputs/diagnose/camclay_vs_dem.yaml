# What Cam Clay gets wrong against the DEM (docs/diagnose.md, "The continuum model"): the
# Cam Clay that `fe2dem calibrate` made from the DEM material (porous elasticity, M from the
# triaxial tests' critical state, the hydrostatic test's hardening table) against the same
# DEM material's virtual tests on three paths (data/dem_paths, made by
# bench/diagnose/continuum_data): the thesis's mold compaction with unloading, the drained
# triaxial test at 6e5 Pa and the hydrostatic compression with unloading.
#
# run: fe2dem diagnose inputs/diagnose/camclay_vs_dem.yaml --out out/camclay_vs_dem
# test: --set diagnosis.max_evaluations=40 --set diagnosis.points_per_branch=8
name: Cam Clay (calibrated) against the DEM's mold, triaxial and hydrostatic tests
source: DEM virtual tests of the thesis's material, k1 = 30e5 N/m, test friction 0.1
material: ../../data/calibrated/thesis_material_camclay.yaml
paths:
  - name: mold
    kind: uniaxial_strain
    curve: {file: [../../data/dem_paths/mold_1331_s1.csv, ../../data/dem_paths/mold_1331_s2.csv,
                   ../../data/dem_paths/mold_1331_s3.csv], strain: axial_strain,
            channels: {axial: axial_stress_Pa, lateral: lateral_stress_Pa}}
  - name: triaxial
    kind: triaxial
    confinement: 6.0e5
    curve: {file: [../../data/dem_paths/triaxial_500_s1.csv, ../../data/dem_paths/triaxial_500_s2.csv,
                   ../../data/dem_paths/triaxial_500_s3.csv],
            strain: axial_strain, channels: {q: q_Pa, volumetric_strain: volumetric_strain}}
  - name: hydrostatic
    kind: isotropic
    curve: {file: [../../data/dem_paths/hydrostatic_1331_s1.csv, ../../data/dem_paths/hydrostatic_1331_s2.csv,
                   ../../data/dem_paths/hydrostatic_1331_s3.csv],
            strain: volumetric_strain, branch: unloading,
            channels: {p: p_Pa}}
diagnosis: {max_evaluations: 400, points_per_branch: 30, stress_floor: 0.02}
