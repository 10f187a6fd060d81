#include "grid_plan.h"

#include <algorithm>

#include "hangarplan/geometry/grid_route_check.h"
#include "hangarplan/planning/grid_layer_space.h"
#include "hangarplan/planning/irrt.h"
#include "hangarplan/planning/leg_path.h"

namespace hp {

bool GridPlan::all_planned() const {
  return std::all_of(outcomes.begin(), outcomes.end(), [](const MissionOutcome& o) { return o.plan.has_value(); });
}

std::optional<std::string> recheck_mission(const GridWorld& world, const MissionPlan& plan, double range_m) {
  for (std::size_t k = 0; k < plan.legs.size(); ++k) {
    const PlannedLeg& leg = plan.legs[k];
    if (auto hit = find_grid_collision(world, leg.waypoints_m))
      return "leg " + std::to_string(k + 1) + ": " + hit->description;
    if (polyline_length(leg.waypoints_m) > range_m)
      return "leg " + std::to_string(k + 1) + " is longer than the range";
  }
  return std::nullopt;
}

GridPlan plan_grid_scenario(const Scenario& scenario, const GridPlanOptions& options) {
  GridPlan result{build_grid_setup(scenario), {}, options.seed.value_or(scenario.seed)};
  const GridWorld& world = result.setup.world;

  std::vector<std::unique_ptr<GridLayerSpace>> spaces;
  std::map<int, const LayerSpace*> layers;
  for (int h : scenario.layers_m) {
    spaces.push_back(std::make_unique<GridLayerSpace>(world, h));
    layers[h] = spaces.back().get();
  }
  const HangarGraph graph(result.setup.hangars, scenario.drone.charge_range_m());
  const IrrtParams irrt = scenario.planner.irrt;
  MissionPlannerConfig config;
  config.max_leg_m = scenario.drone.range_m();
  config.leg_iterations = scenario.planner.leg_iterations;
  config.leg_time_s = scenario.planner.leg_time_s;
  config.max_replans = scenario.planner.max_replans;
  config.seed = result.seed;
  MissionPlanner planner(graph, layers, [irrt](const LayerSpace& s) { return std::make_unique<Irrt>(s, irrt); },
                         config);

  for (std::size_t k = 0; k < scenario.missions.size(); ++k) {
    const MissionSpec& m = scenario.missions[k];
    const MissionEnds ends = result.setup.missions[k];
    MissionRequest request{m.id, ends.start, ends.goal, m.layer_m.value_or(scenario.layers_m.front())};
    MissionOutcome outcome = planner.plan(request);
    if (outcome.plan) {
      if (auto wrong = recheck_mission(world, *outcome.plan, config.max_leg_m)) {
        outcome.failure = "mission " + m.id + ": internal error, the planned route fails its re-check: " + *wrong;
        outcome.plan.reset();
      }
    }
    result.outcomes.push_back(std::move(outcome));
  }
  return result;
}

}  // namespace hp
