add_library(fe2dem_micro
  particles.cpp
  contact/luding_normal.cpp
  contact/contact_law.cpp
  cell/walls.cpp
  cell/periodic_cell.cpp
  system.cpp
  measurements.cpp
  crushing.cpp
  run.cpp
  io/input.cpp
  io/units.cpp
  io/deck.cpp
  io/output.cpp
  io/checkpoint.cpp
  io/hdf5_file.cpp
  io/units_check.cpp
  io/csv_table.cpp
  lab/mix_design.cpp
  lab/mold_check.cpp
  lab/preparation.cpp
  lab/protocols.cpp
  lab/sweep.cpp
)
target_include_directories(fe2dem_micro PUBLIC ${PROJECT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(fe2dem_micro PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
  ${HDF5_C_LIBRARIES} MPI::MPI_C)
target_compile_definitions(fe2dem_micro PUBLIC FE2DEM_VERSION="${PROJECT_VERSION}")
