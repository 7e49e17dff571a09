add_library(fe2dem_coupling
  network_tangent.cpp
  dem_rve.cpp
  rve_spec.cpp
  probe.cpp
)
target_include_directories(fe2dem_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fe2dem_coupling PUBLIC fe2dem_micro MPI::MPI_CXX)
