# What every part uses and nothing of the physics: errors, formatting, hashing, types,
# clocks, the YAML input layer and units, HDF5, CSV, output staging, threads over work items.
add_library(fe2dem_base
  input.cpp
  units.cpp
  output.cpp
  hdf5_file.cpp
  csv_table.cpp
  parallel.cpp
  memory.cpp
)
fe2dem_include_root(fe2dem_base base)
target_include_directories(fe2dem_base PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(fe2dem_base PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
  ${HDF5_C_LIBRARIES} MPI::MPI_C Threads::Threads)
target_compile_definitions(fe2dem_base PUBLIC FE2DEM_VERSION="${PROJECT_VERSION}")
# The two third-party headers nearly every file reads (nlohmann/json through base/input.h,
# Eigen through base/types.h), parsed once per target instead of once per file.
target_precompile_headers(fe2dem_base PUBLIC <nlohmann/json.hpp> <Eigen/Dense>)
if(FE2DEM_SANITIZE)
  # The sanitizers' default options: an object file on every program's link line, so that its
  # definitions replace the runtime's weak ones (an archive member would never be pulled in).
  add_library(fe2dem_sanitize_defaults OBJECT sanitize.cpp)
  target_link_libraries(fe2dem_base INTERFACE $<TARGET_OBJECTS:fe2dem_sanitize_defaults>)
  add_dependencies(fe2dem_base fe2dem_sanitize_defaults)
endif()
