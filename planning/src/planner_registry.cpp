#include "hangarplan/planning/planner_registry.h"

#include <algorithm>
#include <stdexcept>

#include "hangarplan/planning/optimal_planner.h"

namespace hp {

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names{"irrt", "irrt-paper", "rrt", "rrtstar", "optimal"};
  return names;
}

bool is_planner_name(const std::string& name) {
  const auto& names = planner_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::unique_ptr<LocalPlanner> make_planner(const std::string& name, const LayerSpace& space, const PlannerParams& params) {
  if (name == "irrt" || name == "irrt-paper") {
    IrrtParams p = params.irrt;
    p.shortcut = name == "irrt";
    return std::make_unique<Irrt>(space, p);
  }
  if (name == "rrt" || name == "rrtstar") return std::make_unique<Rrt>(space, name == "rrtstar", params.rrt);
  if (name == "optimal") return std::make_unique<OptimalPlanner>(space);
  throw std::invalid_argument("unknown planner \"" + name + "\"");
}

}  // namespace hp
