#include "grid_plan.h"

#include <algorithm>

#include "hangarplan/geometry/grid_route_check.h"
#include "hangarplan/planning/grid_layer_space.h"
#include "hangarplan/planning/planner_registry.h"
#include "hangarplan/planning/leg_path.h"
#include "input_error.h"

namespace hp {

bool GridPlan::all_planned() const {
  return std::all_of(missions.begin(), missions.end(), [](const MissionResult& m) { return m.outcome.plan.has_value(); });
}

std::vector<double> leg_lengths_m(const MissionPlan& plan) {
  std::vector<double> out;
  for (const PlannedLeg& leg : plan.legs) out.push_back(leg.length_m);
  return out;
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

namespace {

ChargingStrategy strategy_for(const Scenario& s, const GridPlanOptions& options) {
  const std::string name = options.strategy.value_or(s.charging.strategy);
  auto strategy = make_strategy(name, s.charging.preset, s.charging.dynamic);
  if (!strategy) throw InputError("--strategy", name, "unknown strategy (expected CC100, DCC, MCC100, DMCC or <cc|mcc>+<full|dynamic>)");
  return *strategy;
}

}  // namespace

GridPlan plan_grid_scenario(const Scenario& scenario, const GridPlanOptions& options) {
  GridPlan result{build_grid_setup(scenario), {}, options.seed.value_or(scenario.seed), strategy_for(scenario, options),
                  {scenario.drone.range_m(), scenario.drone.speed_mps, scenario.charging.reserve_soc, 1.0}};
  const GridWorld& world = result.setup.world;

  std::vector<std::unique_ptr<GridLayerSpace>> spaces;
  std::map<int, const LayerSpace*> layers;
  for (int h : scenario.layers_m) {
    spaces.push_back(std::make_unique<GridLayerSpace>(world, h));
    layers[h] = spaces.back().get();
  }
  const HangarGraph graph(result.setup.hangars, scenario.drone.charge_range_m());
  const PlannerParams params = scenario.planner.params;
  const std::string planner_name = options.planner.value_or(scenario.planner.name);
  if (!is_planner_name(planner_name)) throw InputError("--planner", planner_name, "unknown planner (expected irrt, irrt-paper, rrt, rrtstar or optimal)");
  MissionPlannerConfig config;
  config.max_leg_m = result.energy.max_leg_m();
  config.leg_iterations = scenario.planner.leg_iterations;
  config.leg_time_s = scenario.planner.leg_time_s;
  config.max_replans = scenario.planner.max_replans;
  config.seed = result.seed;
  MissionPlanner planner(graph, layers, [params, planner_name](const LayerSpace& s) { return make_planner(planner_name, s, params); },
                         config);

  // Coarse plans and their priorities.
  const std::size_t n = scenario.missions.size();
  result.missions.resize(n);
  std::vector<PathFeatures> features;
  std::vector<std::size_t> ranked;  // missions with a coarse plan
  for (std::size_t k = 0; k < n; ++k) {
    const MissionEnds ends = result.setup.missions[k];
    MissionResult& r = result.missions[k];
    r.layer_pinned = scenario.missions[k].layer_m.has_value();
    r.coarse_sequence = planner.coarse_sequence(ends.start, ends.goal);
    if (!r.coarse_sequence) continue;
    std::vector<Vec2> polyline;
    for (int h : *r.coarse_sequence) polyline.push_back(result.setup.hangars[h].xy());
    features.push_back(path_features(polyline, *spaces.front()));
    ranked.push_back(k);
  }
  const std::vector<Priority> priorities = mission_priorities(features, scenario.priority);
  std::vector<Priority> free_priorities;
  std::vector<std::size_t> free_missions;
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    result.missions[ranked[i]].priority = priorities[i];
    if (!result.missions[ranked[i]].layer_pinned) {
      free_priorities.push_back(priorities[i]);
      free_missions.push_back(ranked[i]);
    }
  }
  const std::vector<int> assigned = assign_layers(free_priorities, scenario.layers_m);
  std::vector<int> layer_of(n, scenario.layers_m.front());
  for (std::size_t k = 0; k < n; ++k)
    if (scenario.missions[k].layer_m) layer_of[k] = *scenario.missions[k].layer_m;
  for (std::size_t i = 0; i < free_missions.size(); ++i) layer_of[free_missions[i]] = assigned[i];

  // Fine plans, re-checks and schedules.
  for (std::size_t k = 0; k < n; ++k) {
    const MissionSpec& m = scenario.missions[k];
    const MissionEnds ends = result.setup.missions[k];
    MissionResult& r = result.missions[k];
    r.outcome = planner.plan({m.id, ends.start, ends.goal, layer_of[k]});
    if (!r.outcome.plan) continue;
    if (auto wrong = recheck_mission(world, *r.outcome.plan, config.max_leg_m)) {
      r.outcome.failure = "mission " + m.id + ": internal error, the planned route fails its re-check: " + *wrong;
      r.outcome.plan.reset();
      continue;
    }
    Schedule schedule = schedule_mission(leg_lengths_m(*r.outcome.plan), m.release_s, result.energy, result.strategy);
    if (!schedule.feasible()) {
      r.outcome.failure = "mission " + m.id + ": " + schedule.failure;
      r.outcome.plan.reset();
      continue;
    }
    r.schedule = std::move(schedule);
  }
  return result;
}

}  // namespace hp
