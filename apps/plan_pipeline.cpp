#include "plan_pipeline.h"

#include <algorithm>

#include "grid_setup.h"
#include "hangarplan/planning/leg_path.h"
#include "hangarplan/planning/planner_registry.h"
#include "input_error.h"

namespace hp {

bool ScenarioPlan::all_planned() const {
  return std::all_of(missions.begin(), missions.end(), [](const MissionResult& m) { return m.outcome.plan.has_value(); });
}

std::vector<double> leg_lengths_m(const MissionPlan& plan) {
  std::vector<double> out;
  for (const PlannedLeg& leg : plan.legs) out.push_back(leg.length_m);
  return out;
}

std::unique_ptr<PlanWorld> make_world(const Scenario& s, const MeshWorldOptions& mesh) {
  if (s.is_mesh()) return std::make_unique<MeshPlanWorld>(s, mesh);
  return std::make_unique<GridPlanWorld>(build_grid_setup(s), s.layers_m, s.origin);
}

ScenarioPlan plan_scenario(const Scenario& s, const PlanOptions& options) {
  return plan_in_world(s, make_world(s, options.mesh), options);
}

ScenarioPlan plan_in_world(const Scenario& scenario, std::unique_ptr<PlanWorld> world, const PlanOptions& options) {
  const std::string strategy_name = options.strategy.value_or(scenario.charging.strategy);
  auto strategy = make_strategy(strategy_name, scenario.charging.preset, scenario.charging.dynamic);
  if (!strategy)
    throw InputError("--strategy", strategy_name, "unknown strategy (expected CC100, DCC, MCC100, DMCC or <cc|mcc>+<full|dynamic>)");
  const std::string planner_name = options.planner.value_or(scenario.planner.name);
  if (!is_planner_name(planner_name))
    throw InputError("--planner", planner_name, "unknown planner (expected irrt, irrt-paper, rrt, rrtstar or optimal)");

  ScenarioPlan result{std::move(world), {}, options.seed.value_or(scenario.seed), *strategy,
                      {scenario.drone.range_m(), scenario.drone.speed_mps, scenario.charging.reserve_soc, 1.0}};
  const PlanWorld& w = *result.world;
  const HangarGraph graph(w.hangars(), scenario.drone.charge_range_m());
  const PlannerParams params = scenario.planner.params;
  MissionPlannerConfig config;
  config.max_leg_m = result.energy.max_leg_m();
  config.leg_iterations = scenario.planner.leg_iterations;
  config.leg_time_s = scenario.planner.leg_time_s;
  config.max_replans = scenario.planner.max_replans;
  config.seed = result.seed;
  config.check_leg = [&w](const std::vector<Vec3>& waypoints) { return w.check_leg(waypoints); };
  MissionPlanner planner(graph, w.layers(), [params, planner_name](const LayerSpace& s) { return make_planner(planner_name, s, params); },
                         config);

  // Coarse plans and their priorities.
  const std::size_t n = scenario.missions.size();
  result.missions.resize(n);
  std::vector<PathFeatures> features;
  std::vector<std::size_t> ranked;  // missions with a coarse plan
  for (std::size_t k = 0; k < n; ++k) {
    const MissionEnds ends = w.mission_ends()[k];
    MissionResult& r = result.missions[k];
    r.layer_pinned = scenario.missions[k].layer_m.has_value();
    r.coarse_sequence = planner.coarse_sequence(ends.start, ends.goal);
    if (!r.coarse_sequence) continue;
    std::vector<Vec2> polyline;
    for (int h : *r.coarse_sequence) polyline.push_back(w.hangars()[h].xy());
    features.push_back(path_features(polyline, w.buildings()));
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

  // Fine plans (each leg checked by the world as it is planned), range re-check, schedules.
  for (std::size_t k = 0; k < n; ++k) {
    const MissionSpec& m = scenario.missions[k];
    const MissionEnds ends = w.mission_ends()[k];
    MissionResult& r = result.missions[k];
    r.outcome = planner.plan({m.id, ends.start, ends.goal, layer_of[k]});
    if (!r.outcome.plan) continue;
    for (PlannedLeg& leg : r.outcome.plan->legs) {
      leg.within_range = polyline_length(leg.waypoints_m) <= config.max_leg_m;
      if (!leg.check.collision_free || !leg.within_range) {
        r.outcome.failure = "mission " + m.id + ": internal error, a planned leg fails its re-check";
        r.outcome.plan.reset();
        break;
      }
    }
    if (!r.outcome.plan) continue;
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
