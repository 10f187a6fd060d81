#include "hangarplan/planning/planner_registry.h"

#include "hangarplan/planning/optimal_planner.h"

namespace hp {
namespace {

constexpr PlannerKind kKinds[] = {PlannerKind::irrt, PlannerKind::irrt_paper, PlannerKind::rrt, PlannerKind::rrtstar, PlannerKind::optimal};

}  // namespace

const char* planner_name(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::irrt: return "irrt";
    case PlannerKind::irrt_paper: return "irrt-paper";
    case PlannerKind::rrt: return "rrt";
    case PlannerKind::rrtstar: return "rrtstar";
    case PlannerKind::optimal: return "optimal";
  }
  return "irrt";
}

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (PlannerKind k : kKinds) out.push_back(planner_name(k));
    return out;
  }();
  return names;
}

std::optional<PlannerKind> parse_planner(const std::string& name) {
  for (PlannerKind k : kKinds)
    if (name == planner_name(k)) return k;
  return std::nullopt;
}

std::unique_ptr<LocalPlanner> make_planner(PlannerKind kind, const LayerSpace& space, const PlannerParams& params) {
  switch (kind) {
    case PlannerKind::irrt:
    case PlannerKind::irrt_paper: {
      IrrtParams p = params.irrt;
      p.shortcut = kind == PlannerKind::irrt;
      return std::make_unique<Irrt>(space, p);
    }
    case PlannerKind::rrt:
    case PlannerKind::rrtstar: return std::make_unique<Rrt>(space, kind == PlannerKind::rrtstar, params.rrt);
    case PlannerKind::optimal: return std::make_unique<OptimalPlanner>(space);
  }
  return std::make_unique<OptimalPlanner>(space);
}

}  // namespace hp
