# FE2: the DEM RVE as a material point (registered as `dem_rve`), its network tangent and
# the RVE probe.
add_library(fe2dem_coupling
  network_tangent.cpp
  dem_rve.cpp
  dem_rve_material.cpp
  rve_spec.cpp
  probe.cpp
)
fe2dem_include_root(fe2dem_coupling coupling)
target_link_libraries(fe2dem_coupling PUBLIC fe2dem_micro fe2dem_macro MPI::MPI_CXX)
# UMFPACK for the network tangent's sparse LU: SuiteSparse comes with PETSc
# (libpetsc-real-dev depends on libsuitesparse-dev).
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
target_include_directories(fe2dem_coupling PRIVATE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(fe2dem_coupling PRIVATE ${UMFPACK_LIBRARY})
