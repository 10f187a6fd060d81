# The command-line front-ends and nothing else: argument parsing, tables, progress, exit codes.
add_library(hp_commands STATIC
  charge_command.cpp
  check_command.cpp
  demo_command.cpp
  export_command.cpp
  huge_page_heap.cpp
  mosaic_command.cpp
  plan_command.cpp
  store_command.cpp
  table.cpp
  tiles_command.cpp
  validate_command.cpp
  world_options.cpp
)
target_include_directories(hp_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hp_commands PUBLIC hp_store PRIVATE CLI11::CLI11)

add_executable(hangarplan main.cpp)
target_link_libraries(hangarplan PRIVATE hp_commands CLI11::CLI11)

# The benchmark: our planners against each other, OMPL's and the optimum. OMPL is used here only.
find_package(ompl REQUIRED)
add_executable(hangarbench bench/hangarbench_main.cpp bench/cityjson_benchmark.cpp bench/fleet_benchmark.cpp bench/mesh_benchmark.cpp bench/planner_benchmark.cpp bench/ompl_planner.cpp bench/scale_benchmark.cpp bench/store_benchmark.cpp bench/viewer_benchmark.cpp)
target_include_directories(hangarbench PRIVATE bench ${OMPL_INCLUDE_DIRS})
target_link_libraries(hangarbench PRIVATE hp_commands CLI11::CLI11 ${OMPL_LIBRARIES})
