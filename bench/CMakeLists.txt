# Programs of the benchmarks (bench/*/run); not part of the tests.
add_executable(fe2dem_hold_study fe2/hold_study.cpp)
fe2dem_include_root(fe2dem_hold_study bench)
target_link_libraries(fe2dem_hold_study PRIVATE fe2dem_coupling)
