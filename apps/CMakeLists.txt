add_executable(fe2dem fe2dem.cpp lab_commands.cpp cases.cpp sweep_command.cpp calibrate_command.cpp compare_command.cpp macro_command.cpp probe_command.cpp
  diagnose_command.cpp)
fe2dem_include_root(fe2dem apps)
target_link_libraries(fe2dem PRIVATE fe2dem_base fe2dem_micro fe2dem_macro fe2dem_coupling fe2dem_lab
  fe2dem_diagnose)
