# The DEM engine: particles, contact laws, walls, periodic cell, integrator, measurements,
# crushing, preparation, the stages of a deck and their records.
add_library(fe2dem_micro
  particles.cpp
  contact/luding_normal.cpp
  contact/contact_law.cpp
  contact/sublaws.cpp
  cell/walls.cpp
  cell/periodic_cell.cpp
  neighbour_list.cpp
  system.cpp
  measurements.cpp
  quasi_static.cpp
  crushing.cpp
  run.cpp
  io/deck.cpp
  io/checkpoint.cpp
  io/snapshots.cpp
  preparation.cpp
  stage_record.cpp
)
fe2dem_include_root(fe2dem_micro micro)
target_link_libraries(fe2dem_micro PUBLIC fe2dem_base)
