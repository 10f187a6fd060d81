add_library(hp_planning
  src/altitude_assignment.cpp
  src/goal_connection.cpp
  src/grid_layer_space.cpp
  src/hangar_graph.cpp
  src/hangar_layout.cpp
  src/corridor.cpp
  src/irrt.cpp
  src/optimal_planner.cpp
  src/path_shortcut.cpp
  src/planner_registry.cpp
  src/rrt.cpp
  src/search_tree.cpp
  src/termination.cpp
  src/leg_path.cpp
  src/mesh_layer_space.cpp
  src/mission_planner.cpp
)
target_include_directories(hp_planning PUBLIC include)
target_link_libraries(hp_planning PUBLIC hp_geometry)
