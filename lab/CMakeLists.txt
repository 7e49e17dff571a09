# The thesis's laboratory: mix design, mold check, units check, the analyses of its tests
# (compaction, hydrostatic, triaxial), Cam Clay calibration from them, and sweeps.
add_library(fe2dem_lab
  mix_design.cpp
  mold_check.cpp
  units_check.cpp
  protocols.cpp
  calibration.cpp
  yield_surface.cpp
  compare.cpp
  sweep.cpp
)
fe2dem_include_root(fe2dem_lab lab)
target_link_libraries(fe2dem_lab PUBLIC fe2dem_micro)
