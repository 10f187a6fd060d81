#pragma once
// hangarplan demo: the built-in example that needs no outside data. It generates a city (procedural
// blocks and towers), writes it as a binary STL and a mesh scenario beside it, and plans that scenario
// as `hangarplan plan` does, through the same assimp import, voxelizer and checks as a real city.

#include <cstdint>
#include <ostream>
#include <string>

#include "plan_command.h"

namespace hp {

struct DemoOptions {
  std::string dir = "demo";  // gets demo_city.stl, demo_city.json and plan.json
  std::uint64_t seed = 7;
  double size_m = 720.0;     // the city's side, rounded to whole 90 m blocks
  PlanCommandOptions plan;   // scenario and output are filled in
};

int run_demo_command(DemoOptions options, TerminalDiagnostics& diagnostics, std::ostream& out, std::ostream& err);

// The demo scenario for a city mesh file name (relative to the scenario) and the city's side.
std::string demo_scenario_json(const std::string& mesh_file, std::uint64_t seed, double side_m);

}  // namespace hp
