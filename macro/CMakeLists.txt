add_library(fe2dem_macro
  material/hardening.cpp
  material/cam_clay.cpp
  fe/element.cpp
  fe/deck.cpp
  fe/solid.cpp
  fe/fields.cpp
  fe/run.cpp
)
target_include_directories(fe2dem_macro PUBLIC ${PROJECT_SOURCE_DIR})
# fe2dem_micro provides the shared I/O layer (HDF5, input maps, output folders).
target_link_libraries(fe2dem_macro PUBLIC fe2dem_coupling fe2dem_micro PkgConfig::PETSC MPI::MPI_CXX)
