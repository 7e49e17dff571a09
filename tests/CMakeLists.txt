add_executable(fe2dem_tests
  micro/contact/test_luding_normal.cpp
  micro/contact/test_tangential.cpp
  micro/contact/test_mastic.cpp
  micro/test_collisions.cpp
  micro/test_conservation.cpp
  micro/test_crushing.cpp
  micro/cell/test_periodic_cell.cpp
  micro/cell/test_walls.cpp
  micro/io/test_deck.cpp
  micro/io/test_restart_units.cpp
  micro/io/test_units_check.cpp
  micro/lab/test_mix_design.cpp
  micro/lab/test_protocols.cpp
  micro/lab/test_thesis_lab.cpp
  macro/material/test_cam_clay.cpp
  macro/fe/test_solid.cpp
  macro/fe/test_ranks.cpp
  macro/fe/test_run.cpp
  macro/test_thesis_camclay.cpp
  coupling/test_dem_rve.cpp
  coupling/test_fe2.cpp
  diagnose/test_dataset.cpp
  diagnose/test_diagnose.cpp
  test_inputs.cpp
)
target_include_directories(fe2dem_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fe2dem_tests PRIVATE fe2dem_micro fe2dem_coupling fe2dem_macro fe2dem_diagnose GTest::gtest_main)
target_compile_definitions(fe2dem_tests PRIVATE FE2DEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FE2DEM_BINARY="$<TARGET_FILE:fe2dem>" FE2DEM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(fe2dem_tests fe2dem)
include(GoogleTest)
gtest_discover_tests(fe2dem_tests DISCOVERY_TIMEOUT 60)

# ParaView-readiness of the snapshot files (Debian's python3 with python3-h5py).
add_test(NAME xdmf_snapshots_open_in_paraview
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf.py $<TARGET_FILE:fe2dem>
          ${PROJECT_SOURCE_DIR}/inputs/examples/periodic_triaxial.yaml)
add_test(NAME xdmf_fields_open_in_paraview
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf.py $<TARGET_FILE:fe2dem>
          ${PROJECT_SOURCE_DIR}/inputs/examples/macro_tilted_platen.yaml macro)
