#pragma once
// The local planners by name, so that scenarios, the CLI and the benchmark pick them the same way.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hangarplan/planning/irrt.h"
#include "hangarplan/planning/local_planner.h"
#include "hangarplan/planning/rrt.h"

namespace hp {

struct PlannerParams {
  IrrtParams irrt;
  RrtParams rrt;
};

// irrt, irrt-paper, rrt, rrtstar, optimal.
const std::vector<std::string>& planner_names();
bool is_planner_name(const std::string& name);
// Throws std::invalid_argument for an unknown name.
std::unique_ptr<LocalPlanner> make_planner(const std::string& name, const LayerSpace& space, const PlannerParams& params);

}  // namespace hp
