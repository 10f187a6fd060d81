#pragma once
// Independent re-check of a grid plan.json, as an outside checker would do it: rebuilds the world
// from the plan's own heights and tests every waypoint segment with the per-cell brute force.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hp::test {

// Returns the problems found (empty: the plan is sound).
std::vector<std::string> check_grid_plan(const nlohmann::json& plan);

std::string run_command(const std::string& command, int* exit_code);
std::string read_text(const std::string& path);
// A path in the test process's own temporary folder, removed when the process ends
// (HANGARPLAN_KEEP_TEST_FILES keeps it).
std::string temp_path(const std::string& name);

}  // namespace hp::test
