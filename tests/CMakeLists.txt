find_package(Catch2 REQUIRED)
include(Catch)

# One executable for the whole suite: catch.hpp is expensive to compile, so it is compiled once (in
# the main library) and every test file only includes the declarations.
add_executable(hp_tests
  test_altitude.cpp
  test_bad_inputs.cpp
  test_cell_mask.cpp
  test_charging.cpp
  test_export.cpp
  test_grid_generator.cpp
  test_hangar_graph.cpp
  test_hangar_layout.cpp
  test_irrt.cpp
  test_leg_path.cpp
  test_planners.cpp
  test_scenario.cpp
  test_search_tree.cpp
  test_same_plans.cpp
  test_cli_plan.cpp
  test_cli_mesh.cpp
  test_mesh_import.cpp
  test_mesh_layer_space.cpp
  test_voxels.cpp
  support/geometry_reference.cpp
  support/mesh_files.cpp
  support/brute_force_grid.cpp
  support/plan_check.cpp
  support/city_data.cpp
)
target_include_directories(hp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(assimp 5.2 REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
target_include_directories(hp_tests PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(hp_tests PRIVATE hp_commands assimp::assimp ${GeographicLib_LIBRARIES} Catch2::Catch2WithMain)
target_compile_definitions(hp_tests PRIVATE
  HANGARPLAN_CLI="$<TARGET_FILE:hangarplan>"
  HANGARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(hp_tests hangarplan)
# A test that needs the city data and does not find it prints this line: ctest counts it as skipped.
catch_discover_tests(hp_tests PROPERTIES SKIP_REGULAR_EXPRESSION "HANGARPLAN-SKIP:")
