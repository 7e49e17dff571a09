cmake_minimum_required(VERSION 3.22)
# C is enabled because CMake's FindHDF5 needs it for the parallel (Open MPI) build.
project(fe2dem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# No -march=native and no -ffast-math: results must be bitwise reproducible on every
# machine of the same architecture (determinism, restart continuity).
# -fno-math-errno lets sqrt compile to one instruction; it changes no result.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -fno-math-errno")
add_compile_options(-Wall -Wextra -Wpedantic)

option(FE2DEM_TESTS "Build the GoogleTest suite" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer (scripts/test --sanitize): any finding stops
# the program with a report, so a test that meets one fails.
option(FE2DEM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(FE2DEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(WARNING "HDF5 found is not the parallel build; install libhdf5-openmpi-dev")
endif()
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED)  # the diagnosis's BOBYQA (diagnosis.optimizer)

# Layering (docs/design.md): base <- {micro, macro} <- coupling; lab and diagnose above
# them; apps on top. A library's headers are reachable only through its include root, a
# folder in the build tree that holds one link to the library's source folder, and a target
# sees that root only by linking the library: a target that does not link a library cannot
# include its headers (the Layering test shows it).
function(fe2dem_include_root target folder)
  set(root "${PROJECT_BINARY_DIR}/include/${folder}")
  file(MAKE_DIRECTORY "${root}")
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${folder}" "${root}/${folder}" SYMBOLIC)
  target_include_directories(${target} PUBLIC "${root}")
endfunction()

add_subdirectory(base)
add_subdirectory(micro)
add_subdirectory(macro)
add_subdirectory(coupling)
add_subdirectory(lab)
add_subdirectory(diagnose)
add_subdirectory(apps)
add_subdirectory(bench)

if(FE2DEM_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
