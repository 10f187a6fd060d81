#include "hangarplan/planning/pipeline.h"

#include <algorithm>

#include "hangarplan/planning/grid_plan_world.h"
#include "hangarplan/planning/leg_path.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "hangarplan/planning/planner_registry.h"

namespace hp {

bool MissionsPlan::all_planned() const {
  return std::all_of(missions.begin(), missions.end(), [](const MissionResult& m) { return m.outcome.plan.has_value(); });
}

std::vector<double> leg_lengths_m(const MissionPlan& plan) {
  std::vector<double> out;
  for (const PlannedLeg& leg : plan.legs) out.push_back(leg.length_m);
  return out;
}

BuiltWorld build_world(const Scenario& s, const WorldBuildOptions& options, Diagnostics& diagnostics) {
  if (const GridSpec* grid = s.grid()) {
    GridBuild g = build_grid_world(s, *grid);
    return {std::move(g.world), std::move(g.mission_ends)};
  }
  MeshWorldConfig config;
  config.file = s.file;
  config.mesh = *s.mesh();
  config.layers_m = s.layers_m;
  config.clearance_m = s.drone.clearance_m();
  config.hangar_spacing_m = s.hangars.spacing_m;
  config.cache_dir = options.cache_dir;
  config.max_memory_bytes = options.max_memory_bytes;
  std::vector<MissionEnds> ends;
  auto world = std::make_unique<MeshPlanWorld>(
      config,
      [&](const PadSites& sites) {
        HangarPlacement placement = place_hangars(sites, s);
        ends = std::move(placement.mission_ends);
        return std::move(placement.hangars);
      },
      diagnostics);
  return {std::move(world), std::move(ends)};
}

ScenarioPlan plan_scenario(const Scenario& s, const WorldBuildOptions& options, Diagnostics& diagnostics) {
  BuiltWorld built = build_world(s, options, diagnostics);
  MissionsPlan plan = plan_missions(s, *built.world, built.mission_ends);
  return {std::move(built), std::move(plan)};
}

MissionsPlan plan_missions(const Scenario& scenario, const World& w, const std::vector<MissionEnds>& ends) {
  MissionsPlan result{{}, make_strategy(scenario.charging.strategy, scenario.charging.preset, scenario.charging.dynamic),
                      {scenario.drone.range_m(), scenario.drone.speed_mps, scenario.charging.reserve_soc, 1.0}};
  const HangarGraph graph(w.hangars(), scenario.drone.charge_range_m());
  const PlannerParams params = scenario.planner.params;
  const PlannerKind kind = scenario.planner.kind;
  MissionPlannerConfig config;
  config.max_leg_m = result.energy.max_leg_m();
  config.leg_iterations = scenario.planner.leg_iterations;
  config.leg_time_s = scenario.planner.leg_time_s;
  config.max_replans = scenario.planner.max_replans;
  config.seed = scenario.seed;
  config.check_leg = [&w](const std::vector<Vec3>& waypoints) { return w.check_leg(waypoints); };
  MissionPlanner planner(graph, w.layers(), [params, kind](const LayerSpace& s) { return make_planner(kind, s, params); }, config);

  // Coarse plans and their priorities.
  const std::size_t n = scenario.missions.size();
  result.missions.resize(n);
  std::vector<PathFeatures> features;
  std::vector<std::size_t> ranked;  // missions with a coarse plan
  for (std::size_t k = 0; k < n; ++k) {
    MissionResult& r = result.missions[k];
    r.layer_pinned = scenario.missions[k].layer_m.has_value();
    r.coarse_sequence = planner.coarse_sequence(ends[k].start, ends[k].goal);
    if (!r.coarse_sequence) continue;
    std::vector<Vec2> polyline;
    for (int h : *r.coarse_sequence) polyline.push_back(w.hangars()[h].xy());
    features.push_back(path_features(polyline, w.footprint()));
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
    MissionResult& r = result.missions[k];
    r.outcome = planner.plan({m.id, ends[k].start, ends[k].goal, layer_of[k]});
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
