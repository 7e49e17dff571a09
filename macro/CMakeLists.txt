# The finite-strain FE solver (PETSc): mesh, boundaries, element integrator over the
# material-point interface, SNES driver and step control, fields and checkpoints; the
# materials it owns (Hencky elasticity, Cam Clay) and the registry others add to.
add_library(fe2dem_macro
  material/hardening.cpp
  material/cam_clay.cpp
  material/cam_clay_subloading.cpp
  material/cam_clay_material.cpp
  material/registry.cpp
  fe/element.cpp
  fe/deck.cpp
  fe/mesh.cpp
  fe/boundaries.cpp
  fe/drum.cpp
  fe/passes.cpp
  fe/integrator.cpp
  fe/solid.cpp
  fe/solid_state.cpp
  fe/solid_post.cpp
  fe/petsc_check.cpp
  fe/fields.cpp
  fe/run.cpp
)
fe2dem_include_root(fe2dem_macro macro)
target_link_libraries(fe2dem_macro PUBLIC fe2dem_base PkgConfig::PETSC MPI::MPI_CXX)
