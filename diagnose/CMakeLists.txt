add_library(fe2dem_diagnose
  dataset.cpp
  forward_model.cpp
  mechanisms.cpp
  fit.cpp
  structure.cpp
  diagnose.cpp
  synthesize.cpp
)
target_include_directories(fe2dem_diagnose PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fe2dem_diagnose PUBLIC fe2dem_micro Threads::Threads)
target_compile_definitions(fe2dem_diagnose PRIVATE FE2DEM_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
