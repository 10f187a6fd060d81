#include "hangarplan/planning/planner_registry.h"

#include <algorithm>

#include "hangarplan/geometry/rng.h"

#include "hangarplan/planning/optimal_planner.h"
#include "hangarplan/planning/lattice_planner.h"

namespace hp {
namespace {

constexpr PlannerKind kKinds[] = {PlannerKind::irrt, PlannerKind::irrt_paper, PlannerKind::rrt, PlannerKind::rrtstar, PlannerKind::optimal, PlannerKind::lattice};

}  // namespace

const char* planner_name(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::irrt: return "irrt";
    case PlannerKind::irrt_paper: return "irrt-paper";
    case PlannerKind::rrt: return "rrt";
    case PlannerKind::rrtstar: return "rrtstar";
    case PlannerKind::optimal: return "optimal";
    case PlannerKind::lattice: return "lattice";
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

std::string planner_list() {
  const std::vector<std::string>& names = planner_names();
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) out += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  return out;
}

bool searches_lattice(std::string_view planner) { return planner == "optimal" || planner == "lattice"; }

std::size_t leg_iterations_for(std::string_view planner, std::size_t configured) {
  return searches_lattice(planner) ? std::max(configured, kSearchIterations) : configured;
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
    case PlannerKind::lattice: return std::make_unique<LatticePlanner>(space);
  }
  return std::make_unique<OptimalPlanner>(space);
}

std::uint64_t planner_settings_key(PlannerKind kind, const PlannerParams& p) {
  KeyHash key;
  key.add(planner_name(kind));
  const IrrtParams& i = p.irrt;
  key.add(i.paths).add(i.shortcut ? 1 : 0).add(i.goal_threshold_steps).add(i.neighbourhood_steps).add(i.padding_steps).add(static_cast<std::int64_t>(i.widen_after_steps));
  key.add(i.goal_probability_low).add(i.goal_probability_mid).add(i.goal_probability_high).add(i.rho_mid).add(i.rho_high);
  const RrtParams& r = p.rrt;
  key.add(r.paths).add(r.step_steps).add(r.goal_bias).add(r.goal_threshold_steps).add(r.padding_steps).add(r.gamma_factor).add(r.rewire_max_steps);
  return key.value();
}

}  // namespace hp
