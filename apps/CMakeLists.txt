add_executable(fe2dem fe2dem.cpp)
target_link_libraries(fe2dem PRIVATE fe2dem_micro)
