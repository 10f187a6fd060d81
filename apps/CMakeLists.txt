# Scenario loading, plan output and the commands, shared by the CLI and the tests.
add_library(hp_app
  atomic_file.cpp
  charge_table.cpp
  grid_plan.cpp
  grid_setup.cpp
  json_view.cpp
  plan_command.cpp
  plan_json.cpp
  scenario.cpp
  table.cpp
)
target_include_directories(hp_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hp_app PUBLIC hp_planning hp_charging nlohmann_json::nlohmann_json)

add_executable(hangarplan main.cpp)
target_link_libraries(hangarplan PRIVATE hp_app CLI11::CLI11)
