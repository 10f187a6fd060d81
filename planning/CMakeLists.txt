# The planners, the World interface, its grid and mesh worlds, hangar placement and the pipeline.
# The scenario and result types they work on live here too; data/ only reads and writes them.
add_library(hp_planning
  src/altitude_assignment.cpp
  src/corridor.cpp
  src/goal_connection.cpp
  src/grid_layer_space.cpp
  src/grid_plan_world.cpp
  src/grid_validation.cpp
  src/hangar_graph.cpp
  src/hangar_layout.cpp
  src/fleet_check.cpp
  src/fleet_slack.cpp
  src/flight_surface.cpp
  src/fleet_planner.cpp
  src/fleet_search.cpp
  src/layer_network.cpp
  src/fleet_timeline.cpp
  src/flight_index.cpp
  src/hangar_placement.cpp
  src/irrt.cpp
  src/lattice_moves.cpp
  src/lattice_planner.cpp
  src/leg_path.cpp
  src/mesh_layer_space.cpp
  src/mesh_plan_world.cpp
  src/mesh_scene.cpp
  src/tile_sources.cpp
  src/leg_library.cpp
  src/setting_keys.cpp
  src/leg_store.cpp
  src/mission_planner.cpp
  src/pad_reservations.cpp
  src/fleet_reservations.cpp
  src/optimal_planner.cpp
  src/path_shortcut.cpp
  src/pipeline.cpp
  src/planner_registry.cpp
  src/random_missions.cpp
  src/rrt.cpp
  src/search_tree.cpp
  src/termination.cpp
)
target_include_directories(hp_planning PUBLIC include)
target_link_libraries(hp_planning PUBLIC hp_geometry hp_exact hp_charging)
