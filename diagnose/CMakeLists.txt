# Measured data -> what the DEM gets wrong -> cause -> extension -> gain.
add_library(fe2dem_diagnose
  dataset.cpp
  forward_model.cpp
  mechanisms.cpp
  fit.cpp
  model_noise.cpp
  structure.cpp
  diagnose.cpp
  outputs.cpp
  synthesize.cpp
  material_paths.cpp
  continuum.cpp
  continuum_fit.cpp
)
fe2dem_include_root(fe2dem_diagnose diagnose)
target_link_libraries(fe2dem_diagnose PUBLIC fe2dem_lab fe2dem_micro fe2dem_macro Threads::Threads PRIVATE NLopt::nlopt)
target_compile_definitions(fe2dem_diagnose PRIVATE FE2DEM_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
