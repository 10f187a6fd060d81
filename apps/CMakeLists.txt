# Scenario loading, plan output and the commands, shared by the CLI and the tests.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(assimp 5.2 REQUIRED)

add_library(hp_app
  export/export_command.cpp
  export/export_common.cpp
  export/export_geojson.cpp
  export/export_gltf.cpp
  export/export_kml.cpp
  export/export_mavlink.cpp
  export/export_svg.cpp
  export/georef.cpp
  export/plan_reader.cpp
  atomic_file.cpp
  charge_table.cpp
  demo_command.cpp
  mesh_world.cpp
  plan_pipeline.cpp
  grid_setup.cpp
  huge_page_heap.cpp
  json_view.cpp
  plan_command.cpp
  plan_json.cpp
  scenario.cpp
  table.cpp
  validate_command.cpp
)
target_include_directories(hp_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(hp_app PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(hp_app PUBLIC hp_planning hp_charging hp_exact nlohmann_json::nlohmann_json PRIVATE ${GeographicLib_LIBRARIES} assimp::assimp)

add_executable(hangarplan main.cpp)
target_link_libraries(hangarplan PRIVATE hp_app CLI11::CLI11)

# The benchmark: our planners against each other, OMPL's and the optimum. OMPL is used here only.
find_package(ompl REQUIRED)
add_executable(hangarbench bench/hangarbench_main.cpp bench/mesh_benchmark.cpp bench/planner_benchmark.cpp bench/ompl_planner.cpp)
target_include_directories(hangarbench PRIVATE bench ${OMPL_INCLUDE_DIRS})
target_link_libraries(hangarbench PRIVATE hp_app CLI11::CLI11 ${OMPL_LIBRARIES})
