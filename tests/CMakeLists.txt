find_package(Catch2 REQUIRED)
include(Catch)
find_package(assimp 5.2 REQUIRED)
find_package(ZLIB REQUIRED)

# A test target per library and one for the command line, each over the library it tests (catch.hpp
# is expensive to compile: its main is compiled once, in Catch2WithMain). Helpers the tests share
# live in hp_test_support.
add_library(hp_test_support STATIC
  support/brute_force_grid.cpp
  support/city_data.cpp
  support/geometry_reference.cpp
  support/mesh_files.cpp
  support/plan_check.cpp
  support/browser.cpp
  support/png_image.cpp
)
target_include_directories(hp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hp_test_support PUBLIC hp_geometry nlohmann_json::nlohmann_json PRIVATE assimp::assimp ZLIB::ZLIB)
target_compile_definitions(hp_test_support PUBLIC HANGARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# hangarplan_tests(NAME LIBS lib... SOURCES file...): ctest names its tests "NAME.test case".
function(hangarplan_tests name)
  cmake_parse_arguments(T "" "" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} hp_test_support Catch2::Catch2WithMain)
  target_compile_definitions(${name} PRIVATE HANGARPLAN_CLI="$<TARGET_FILE:hangarplan>" HANGARPLAN_BENCH="$<TARGET_FILE:hangarbench>")
  # A test that needs the city data and does not find it prints this line: ctest counts it as skipped.
  # A test whose name ctest cannot pass back to Catch (a ';' splits it) would match no test case and
  # pass without running: that fails instead.
  catch_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES SKIP_REGULAR_EXPRESSION "HANGARPLAN-SKIP:" FAIL_REGULAR_EXPRESSION "No test cases matched")
endfunction()

hangarplan_tests(geometry_tests LIBS hp_geometry hp_exact SOURCES
  test_cell_mask.cpp
  test_cityjson.cpp
  test_grid_generator.cpp
  test_mesh_classes.cpp
  test_mesh_import.cpp
  test_tiles.cpp
  test_voxels.cpp
  test_zip_archive.cpp
)
# The zip test writes its archives with minizip's own writer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_MINIZIP REQUIRED IMPORTED_TARGET minizip)
target_link_libraries(geometry_tests PRIVATE PkgConfig::TEST_MINIZIP)
hangarplan_tests(charging_tests LIBS hp_charging SOURCES
  test_charging.cpp
)
hangarplan_tests(planning_tests LIBS hp_planning SOURCES
  test_altitude.cpp
  test_fake_world.cpp
  test_fleet_check.cpp
  test_fleet_planner.cpp
  test_fleet_search.cpp
  test_layer_network.cpp
  test_flight_surface.cpp
  test_flight_index.cpp
  test_hangar_graph.cpp
  test_hangar_layout.cpp
  test_hangar_placement.cpp
  test_irrt.cpp
  test_lattice_planner.cpp
  test_leg_library.cpp
  test_leg_path.cpp
  test_mesh_fleet.cpp
  test_mesh_layer_space.cpp
  test_planners.cpp
  test_search_tree.cpp
  test_setting_errors.cpp
)
hangarplan_tests(data_tests LIBS hp_data SOURCES
  test_geoid.cpp
  test_plan_document.cpp
  test_scenario.cpp
  test_utc_time.cpp
)
hangarplan_tests(cli_tests LIBS hp_data SOURCES
  test_bad_inputs.cpp
  test_cli_bench.cpp
  test_cli_mesh.cpp
  test_cli_plan.cpp
  test_time_buffer.cpp
  test_cli_tiles.cpp
  test_export.cpp
  test_same_plans.cpp
  test_terminal_diagnostics.cpp
  test_viewer.cpp
)
target_include_directories(cli_tests PRIVATE ${CMAKE_SOURCE_DIR}/apps)  # the CLI's own header-only pieces
hangarplan_tests(store_tests LIBS hp_store SOURCES
  test_store.cpp
  test_write_scope.cpp
)
find_package(SQLite3 REQUIRED)
find_package(PostgreSQL REQUIRED)
target_sources(store_tests PRIVATE support/postgres_cluster.cpp)
target_link_libraries(store_tests PRIVATE SQLite::SQLite3 PostgreSQL::PostgreSQL)
add_dependencies(store_tests hangarplan)
# The exports are checked against GeographicLib's own conversions.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
target_include_directories(cli_tests PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(cli_tests PRIVATE ${GeographicLib_LIBRARIES} assimp::assimp)
add_dependencies(cli_tests hangarplan hangarbench)
