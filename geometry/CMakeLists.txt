add_library(hp_geometry
  src/cell_mask.cpp
  src/grid_world.cpp
  src/grid_generator.cpp
  src/grid_route_check.cpp
)
target_include_directories(hp_geometry PUBLIC include)
