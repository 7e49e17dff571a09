add_executable(fe2dem_tests
  micro/contact/test_luding_normal.cpp
)
target_link_libraries(fe2dem_tests PRIVATE fe2dem_micro GTest::gtest_main)
target_compile_definitions(fe2dem_tests PRIVATE FE2DEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FE2DEM_BINARY="$<TARGET_FILE:fe2dem>")
include(GoogleTest)
gtest_discover_tests(fe2dem_tests DISCOVERY_TIMEOUT 60)
