# What Cam Clay gets wrong against the DEM's periodic sample prepared at 6e5 Pa (docs/diagnose.md,
# "The continuum model"): the Cam Clay that `fe2dem calibrate` made from the periodic
# hydrostatic test (data/calibrated/thesis_material_periodic_camclay.yaml) against that test
# itself (a loose sample compressed from 5e3 Pa to 10 MPa, seeds 1-3) and three paths of
# the sample inputs/rve/sample_thesis_material.yaml (500 particles; data/dem_paths, made by
# bench/diagnose/periodic_data): the isotropic load-unload cycles of
# inputs/compare/isotropic_cycles.yaml (stress-controlled: the model is driven by the
# measured p and compared in volumetric strain) and the uniaxial strain to 5 % that starts
# inputs/compare/simple_shear.yaml and its simple shear to gamma = 0.2 at that height (a
# rotation of the principal axes, where Abaqus's K acts), seeds 11-13 each. All three start
# from the prepared state: `confinement: 6.0e5` consolidates the model there first, its
# yield surface at 6e5 Pa times the candidate's OCR.
#
# run: fe2dem diagnose inputs/diagnose/camclay_vs_dem_periodic.yaml --out out/camclay_vs_dem_periodic
# test: --set diagnosis.max_evaluations=40 --set diagnosis.points_per_branch=8
name: Cam Clay (periodic calibration) against the DEM's cycles, uniaxial strain and simple shear from 6e5 Pa and its hydrostatic test
source: DEM periodic sample of the thesis's material, k1 = 30e5 N/m, test friction 0.1, prepared at 6e5 Pa
material: ../../data/calibrated/thesis_material_periodic_camclay.yaml
paths:
  - name: cycles
    kind: isotropic_stress
    confinement: 6.0e5
    curve: {file: [../../data/dem_paths/isotropic_cycles_500_s11.csv, ../../data/dem_paths/isotropic_cycles_500_s12.csv,
                   ../../data/dem_paths/isotropic_cycles_500_s13.csv], strain: p_Pa,
            channels: {volumetric_strain: volumetric_strain}}
  - name: oedometric
    kind: uniaxial_strain
    confinement: 6.0e5
    curve: {file: [../../data/dem_paths/oedometric_500_s11.csv, ../../data/dem_paths/oedometric_500_s12.csv,
                   ../../data/dem_paths/oedometric_500_s13.csv], strain: axial_strain,
            channels: {axial: axial_stress_Pa, lateral: lateral_stress_Pa}}
  - name: shear
    kind: simple_shear
    confinement: 6.0e5
    compaction: 0.05
    curve: {file: [../../data/dem_paths/simple_shear_500_s11.csv, ../../data/dem_paths/simple_shear_500_s12.csv,
                   ../../data/dem_paths/simple_shear_500_s13.csv], strain: shear_strain,
            channels: {shear: shear_stress_Pa, p: p_Pa}}
  - name: hydrostatic
    kind: isotropic
    curve: {file: [../../data/dem_paths/hydrostatic_periodic_500_s1.csv, ../../data/dem_paths/hydrostatic_periodic_500_s2.csv,
                   ../../data/dem_paths/hydrostatic_periodic_500_s3.csv],
            strain: volumetric_strain, channels: {p: p_Pa}}
diagnosis: {max_evaluations: 400, points_per_branch: 30, stress_floor: 0.02}
