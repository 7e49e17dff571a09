add_executable(fe2dem_tests
  micro/contact/test_luding_normal.cpp
  micro/contact/test_tangential.cpp
  micro/contact/test_mastic.cpp
  micro/test_collisions.cpp
  micro/test_conservation.cpp
  micro/test_crushing.cpp
  micro/test_quasi_static.cpp
  micro/cell/test_periodic_cell.cpp
  micro/cell/test_walls.cpp
  micro/io/test_deck.cpp
  micro/io/test_restart_units.cpp
  lab/test_mix_design.cpp
  lab/test_protocols.cpp
  lab/test_calibration.cpp
  lab/test_yield_surface.cpp
  lab/test_compare.cpp
  lab/test_thesis_lab.cpp
  lab/test_units_check.cpp
  macro/material/test_cam_clay.cpp
  macro/material/test_cam_clay_tied.cpp
  macro/material/test_cam_clay_subloading.cpp
  macro/fe/test_solid.cpp
  macro/fe/test_fbar.cpp
  macro/fe/test_drum.cpp
  macro/fe/test_drum_inertia.cpp
  macro/fe/test_ranks.cpp
  macro/fe/test_run.cpp
  macro/test_thesis_camclay.cpp
  coupling/test_dem_rve.cpp
  coupling/test_fe2.cpp
  coupling/test_probe.cpp
  diagnose/test_dataset.cpp
  diagnose/test_diagnose.cpp
  diagnose/test_model_noise.cpp
  diagnose/test_optimizers.cpp
  diagnose/test_continuum.cpp
  test_inputs.cpp
  register_materials.cpp
  private_tmpdir.cpp
)
fe2dem_include_root(fe2dem_tests tests)
target_link_libraries(fe2dem_tests PRIVATE fe2dem_base fe2dem_micro fe2dem_macro fe2dem_coupling fe2dem_lab
  fe2dem_diagnose GTest::gtest_main)
target_compile_definitions(fe2dem_tests PRIVATE FE2DEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FE2DEM_BINARY="$<TARGET_FILE:fe2dem>" FE2DEM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(fe2dem_tests fe2dem)
include(GoogleTest)
# Inputs/EveryInput.* is one test per file under inputs/, listed when the binary is built:
# an input added there makes the build configure again and rebuild the binary.
file(GLOB_RECURSE fe2dem_inputs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/inputs/*.yaml)
set_source_files_properties(test_inputs.cpp PROPERTIES OBJECT_DEPENDS "${fe2dem_inputs}")
gtest_discover_tests(fe2dem_tests DISCOVERY_TIMEOUT 60)

# ParaView-readiness of the snapshot files (Debian's python3 with python3-h5py).
add_test(NAME xdmf_snapshots_open_in_paraview
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf.py $<TARGET_FILE:fe2dem>
          ${PROJECT_SOURCE_DIR}/inputs/examples/periodic_triaxial.yaml)
add_test(NAME xdmf_fields_open_in_paraview
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf.py $<TARGET_FILE:fe2dem>
          ${PROJECT_SOURCE_DIR}/inputs/examples/macro_tilted_platen.yaml macro)

# The malformed-input corpus (tests/corpus/corpus.jsonl, written by make_corpus.py): every
# case a clean error naming the file and the key or line, no crash, hang or touched output.
add_test(NAME Corpus.MalformedInputsAreCleanErrors
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/check_corpus.py $<TARGET_FILE:fe2dem> --jobs 1)

# kill -9 at a checkpoint drawn at random (fixed seeds), then --restart into the same folder:
# every output file equal to an uninterrupted run's (check_kill_restart.py).
set(kill_restart ${CMAKE_CURRENT_SOURCE_DIR}/check_kill_restart.py $<TARGET_FILE:fe2dem>)
add_test(NAME KillRestart.DemRunLeavesTheUninterruptedRunsFiles
  COMMAND /usr/bin/python3 ${kill_restart} dem ${PROJECT_SOURCE_DIR}/inputs/examples/periodic_triaxial.yaml 1
          --set sample.generate.count=216 --set stages[0].duration=2 --set stages[1].duration=1
          --set stages[2].duration=1 --set run.checkpoint_every=2000)
add_test(NAME KillRestart.MacroRunLeavesTheUninterruptedRunsFiles
  COMMAND /usr/bin/python3 ${kill_restart} macro ${PROJECT_SOURCE_DIR}/inputs/examples/macro_tilted_platen.yaml 2
          --set mesh.box.cells=[3,3,3] --set steps.checkpoint_every=1)
add_test(NAME KillRestart.Fe2RunLeavesTheUninterruptedRunsFiles
  COMMAND /usr/bin/python3 ${kill_restart} macro ${PROJECT_SOURCE_DIR}/inputs/examples/fe2_one_element.yaml 3
          --set "material.set=[\"sample.generate.count=100\",\"boundary.periodic.box=[0.032,0.032,0.032]\"]"
          --set steps.end_time=0.2 --set steps.checkpoint_every=1)

# Layering (docs/design.md): probe targets that each link one library and include one
# header, built by the test; those the graph forbids must fail for want of the header.
set(layering_probes)
foreach(probe IN ITEMS
    "base:fe2dem_base:base/types.h:ok"
    "base_micro:fe2dem_base:micro/system.h:fail"
    "micro:fe2dem_micro:micro/system.h:ok"
    "micro_macro:fe2dem_micro:macro/fe/solid.h:fail"
    "macro:fe2dem_macro:macro/material/material_point.h:ok"
    "macro_micro:fe2dem_macro:micro/system.h:fail"
    "macro_coupling:fe2dem_macro:coupling/dem_rve.h:fail"
    "coupling:fe2dem_coupling:coupling/dem_rve.h:ok"
    "lab_macro:fe2dem_lab:macro/fe/deck.h:fail"
    "diagnose_macro:fe2dem_diagnose:macro/material/cam_clay.h:ok"
    "diagnose_coupling:fe2dem_diagnose:coupling/dem_rve.h:fail")
  string(REPLACE ":" ";" parts "${probe}")
  list(GET parts 0 name)
  list(GET parts 1 lib)
  list(GET parts 2 header)
  list(GET parts 3 expect)
  add_library(layering_probe_${name} OBJECT EXCLUDE_FROM_ALL layering/probe.cpp)
  target_link_libraries(layering_probe_${name} PRIVATE ${lib})
  # One header each, without the libraries' precompiled headers (a probe would build its own).
  set_target_properties(layering_probe_${name} PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)
  target_compile_definitions(layering_probe_${name} PRIVATE FE2DEM_PROBE_HEADER="${header}")
  list(APPEND layering_probes "layering_probe_${name}:${expect}")
endforeach()
string(JOIN "," layering_probes ${layering_probes})
add_test(NAME Layering.ForbiddenIncludesFailToCompile
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          "-DPROBES=${layering_probes}" -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check.cmake)
# It runs the build tool on this tree: alone, not beside another build.
set_tests_properties(Layering.ForbiddenIncludesFailToCompile PROPERTIES RUN_SERIAL TRUE)

# The project stands on its own: the README's commands run from a copy of the tree with
# nothing beside it and read nothing outside it (strace).
add_test(NAME Standalone.ReadmeCommandsRunWithoutTheSharedFolder
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_standalone.py ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:fe2dem>)

# The longest of these start first on a fresh clone, where ctest has no timings of its own
# yet (seconds measured on 2 cores; the gtest cases have none and start after them).
set_tests_properties(Standalone.ReadmeCommandsRunWithoutTheSharedFolder PROPERTIES COST 130)
set_tests_properties(Corpus.MalformedInputsAreCleanErrors PROPERTIES COST 100)
set_tests_properties(KillRestart.DemRunLeavesTheUninterruptedRunsFiles KillRestart.Fe2RunLeavesTheUninterruptedRunsFiles
  PROPERTIES COST 20)
