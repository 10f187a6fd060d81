#include "hangarplan/planning/pipeline.h"

#include <algorithm>

#include "hangarplan/planning/fleet_planner.h"
#include "hangarplan/planning/fleet_timeline.h"
#include "hangarplan/planning/grid_plan_world.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/leg_path.h"
#include "hangarplan/planning/leg_store.h"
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

MeshWorldConfig mesh_world_config(const Scenario& s, const WorldBuildOptions& options) {
  MeshWorldConfig config;
  config.file = s.file;
  config.mesh = *s.mesh();
  config.layers_m = s.layers_m;
  config.clearance_m = s.drone.clearance_m();
  config.hangar_spacing_m = s.hangars.spacing_m;
  config.cache_dir = options.cache_dir;
  config.origin = s.origin;
  config.max_memory_bytes = options.max_memory_bytes;
  config.tile_memory_bytes = options.tile_memory_bytes;
  config.workers = options.workers;
  config.lattice_planner = s.planner.kind == PlannerKind::lattice;
  return config;
}

BuiltWorld build_world(const Scenario& s, const WorldBuildOptions& options, Diagnostics& diagnostics) {
  if (const GridSpec* grid = s.grid()) {
    GridBuild g = build_grid_world(s, *grid);
    const GridPlanWorld* kind = g.world.get();
    return {.world = std::move(g.world), .mission_ends = std::move(g.mission_ends), .grid = kind};
  }
  std::vector<MissionEnds> ends;
  auto world = std::make_unique<MeshPlanWorld>(
      mesh_world_config(s, options),
      [&](const PadSites& sites) {
        HangarPlacement placement = place_hangars(sites, s, diagnostics);
        ends = std::move(placement.mission_ends);
        return std::move(placement.hangars);
      },
      diagnostics);
  if (!s.origin && !world->imported().report.origin)
    diagnostics.warning(s.file + ": world.origin: a mesh world without an origin (lat, lon, alt_m of the frame's 0, 0, 0) or a CRS "
                        "(world.crs, or one its CityJSON declares) is nowhere on Earth: the exports that place routes on the earth "
                        "(GeoJSON, KML, CSV, QGC, WPL, F3548) refuse it unless export --origin places it");
  const std::optional<GeoOrigin> placed = world->imported().report.origin ? world->imported().report.origin : s.origin;
  if (placed && !placed->alt_known)
    diagnostics.warning(s.file + ": world.origin.alt_m: how high the frame's z = 0 is above mean sea level is not given" +
                        (s.origin ? std::string("") : " (the CRS has no vertical datum)") +
                        ": exports give heights over the frame (KML relative to the ground, GeoJSON in two dimensions) and refuse "
                        "where only heights above the sea will do (QGC and WPL home, F3548)");
  const MeshPlanWorld* kind = world.get();
  return {.world = std::move(world), .mission_ends = std::move(ends), .mesh = kind};
}

ScenarioPlan plan_scenario(const Scenario& s, const WorldBuildOptions& options, Diagnostics& diagnostics, FleetMode mode, bool every_leg) {
  BuiltWorld built = build_world(s, options, diagnostics);
  if (mode == FleetMode::isolated) {
    MissionsPlan plan = plan_missions(s, *built.world, built.mission_ends, {options.cache_dir, &diagnostics, every_leg});
    FleetTimeline timeline = isolated_timeline(s, *built.world, plan);
    return {std::move(built), std::move(plan), mode, std::move(timeline), std::vector<double>(s.missions.size(), 0.0), {}};
  }
  FleetPlanOptions fleet_options;
  fleet_options.legs = {options.cache_dir, &diagnostics, every_leg};
  fleet_options.progress = &diagnostics;
  FleetPlan fleet = plan_fleet(s, *built.world, built.mission_ends, fleet_options);
  return {std::move(built), std::move(fleet.plan), mode, std::move(fleet.timeline), std::move(fleet.delay_s), fleet.stats};
}

LegLibraryConfig leg_library_config(const Scenario& scenario, const World& w, double max_leg_m, const LegStoreOptions& store) {
  LegLibraryConfig config;
  config.max_leg_m = max_leg_m;
  config.leg_iterations = scenario.planner.leg_iterations;
  config.leg_time_s = scenario.planner.leg_time_s;
  config.seed = scenario.seed;
  config.check_leg = [&w](const std::vector<Vec3>& waypoints) { return w.check_leg(waypoints); };
  if (const auto world_key = w.content_key(); world_key && !store.cache_dir.empty()) {
    KeyHash key;
    key.add("legs").add(kLegPlanningVersion).add(static_cast<std::int64_t>(*world_key)).add(static_cast<std::int64_t>(planner_settings_key(scenario.planner.kind, scenario.planner.params)));
    key.add(static_cast<std::int64_t>(config.leg_iterations)).add(config.leg_time_s).add(static_cast<std::int64_t>(config.seed)).add(max_leg_m);
    key.add(config.exact_fallback ? 1 : 0).add(config.refine_detour).add(config.refine_max_points);
    config.store_key = key.value();
    config.store_file = leg_store_file(store.cache_dir, config.store_key);
  }
  return config;
}

std::vector<int> layers_to_try(const std::vector<int>& layers_m, int own_layer_m, bool pinned) {
  if (pinned) return {own_layer_m};
  std::vector<int> layers = layers_m;
  std::stable_sort(layers.begin(), layers.end(), [&](int a, int b) { return std::abs(a - own_layer_m) < std::abs(b - own_layer_m); });
  return layers;
}

NetworkPlanner::NetworkPlanner(const Scenario& scenario, const World& world, const LegStoreOptions& store)
    : strategy_(make_strategy(scenario.charging.strategy, scenario.charging.preset, scenario.charging.dynamic)),
      energy_{scenario.drone.range_m(), scenario.drone.speed_mps, scenario.charging.reserve_soc, 1.0},
      graph_(world.hangars(), scenario.drone.charge_range_m()),
      legs_(world.hangars(), world.layers(),
            [params = scenario.planner.params, kind = scenario.planner.kind](const LayerSpace& s) { return make_planner(kind, s, params); },
            leg_library_config(scenario, world, energy_.max_leg_m(), store)),
      planner_(graph_, legs_, {energy_.max_leg_m(), scenario.planner.max_replans}),
      diagnostics_(store.diagnostics) {
  if (store.every_leg) plan_every_leg(scenario.layers_m, world);
}

void NetworkPlanner::plan_every_leg(const std::vector<int>& layers_m, const World& world) {
  std::vector<std::tuple<int, int, int>> wanted;
  const int n = static_cast<int>(world.hangars().size());
  for (int layer : layers_m)
    for (int from = 0; from < n; ++from)
      for (int to = 0; to < n; ++to)
        if (from != to && planner_.leg_lower_bound_m(layer, from, to) <= planner_.max_leg_m()) wanted.emplace_back(layer, from, to);
  legs_.plan_all(wanted, world.concurrent_queries() ? 0u : 1u);
  save_legs();
}

void NetworkPlanner::save_legs() {
  try {
    legs_.save();
  } catch (const OutputError& e) {
    if (diagnostics_) diagnostics_->warning(std::string("the leg store: ") + e.what() + " (the plan is not affected; the next run plans its legs again)");
  }
}

ScenarioPlanner::ScenarioPlanner(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, const LegStoreOptions& store)
    : scenario_(scenario), world_(world), ends_(ends), own_(std::make_unique<NetworkPlanner>(scenario, world, store)), network_(*own_) {}

ScenarioPlanner::ScenarioPlanner(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, NetworkPlanner& shared)
    : scenario_(scenario), world_(world), ends_(ends), network_(shared) {}

MissionResult ScenarioPlanner::route(std::size_t k, int layer_m) {
  const MissionSpec& m = scenario_.missions[k];
  MissionResult r;
  r.layer_pinned = m.layer_m.has_value();
  r.outcome = network_.mission_planner().plan({m.id, ends_[k].start, ends_[k].goal, layer_m});
  if (!r.outcome.plan) return r;
  // Every leg re-checked: collision-free by the world's own check, and within range.
  for (PlannedLeg& leg : r.outcome.plan->legs) {
    leg.check = network_.legs().flown_check(layer_m, leg.from, leg.to);
    leg.within_range = polyline_length(leg.waypoints_m) <= network_.energy().max_leg_m();
    if (!leg.check.collision_free || !leg.within_range) {
      r.outcome.failure = "mission " + m.id + ": a planned leg fails its re-check" + (leg.check.problem.empty() ? "" : ": " + leg.check.problem);
      r.outcome.plan.reset();
      return r;
    }
  }
  Schedule schedule = schedule_mission(leg_lengths_m(*r.outcome.plan), m.release_s, network_.energy(), network_.strategy(), scenario_.charging.min_stop_s);
  if (!schedule.feasible()) {
    r.outcome.failure = "mission " + m.id + ": " + schedule.failure;
    r.outcome.plan.reset();
    return r;
  }
  r.schedule = std::move(schedule);
  return r;
}

MissionsPlan ScenarioPlanner::plan_isolated() {
  const Scenario& scenario = scenario_;
  const World& w = world_;
  const MissionPlanner& planner = network_.mission_planner();
  MissionsPlan result{{}, network_.strategy(), network_.energy()};

  // Coarse plans and their priorities.
  const std::size_t n = scenario.missions.size();
  result.missions.resize(n);
  std::vector<PathFeatures> features;
  std::vector<std::size_t> ranked;  // missions with a coarse plan
  std::vector<std::optional<std::vector<int>>> coarse(n);
  for (std::size_t k = 0; k < n; ++k) {
    coarse[k] = planner.coarse_sequence(ends_[k].start, ends_[k].goal);
    if (!coarse[k]) continue;
    std::vector<Vec2> polyline;
    for (int h : *coarse[k]) polyline.push_back(w.hangars()[h].xy());
    features.push_back(path_features(polyline, w.footprint()));
    ranked.push_back(k);
  }
  const std::vector<Priority> priorities = mission_priorities(features, scenario.priority);
  std::vector<Priority> free_priorities;
  std::vector<std::size_t> free_missions;
  std::vector<std::optional<Priority>> priority_of(n);
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    priority_of[ranked[i]] = priorities[i];
    if (!scenario.missions[ranked[i]].layer_m) {
      free_priorities.push_back(priorities[i]);
      free_missions.push_back(ranked[i]);
    }
  }
  const std::vector<int> assigned = assign_layers(free_priorities, scenario.layers_m);
  std::vector<int> layer_of(n, scenario.layers_m.front());
  for (std::size_t k = 0; k < n; ++k)
    if (scenario.missions[k].layer_m) layer_of[k] = *scenario.missions[k].layer_m;
  for (std::size_t i = 0; i < free_missions.size(); ++i) layer_of[free_missions[i]] = assigned[i];

  // Fine plans (each leg checked by the world as it is planned), range re-check, schedules. The legs
  // of the coarse sequences are planned first, on every core where the world allows it: a leg is the
  // same whoever plans it, so this changes the time, never the plan.
  if (w.concurrent_queries()) {
    std::vector<std::tuple<int, int, int>> wanted;
    for (std::size_t k = 0; k < n; ++k)
      if (coarse[k])
        for (std::size_t i = 0; i + 1 < coarse[k]->size(); ++i) {
          const int from = (*coarse[k])[i], to = (*coarse[k])[i + 1];
          // Legs whose climbs alone put them over the range are never asked for: not planned either.
          if (planner.leg_lower_bound_m(layer_of[k], from, to) <= planner.max_leg_m()) wanted.emplace_back(layer_of[k], from, to);
        }
    network_.legs().plan_all(wanted);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const bool pinned = scenario.missions[k].layer_m.has_value();
    for (int layer : layers_to_try(scenario.layers_m, layer_of[k], pinned || !coarse[k])) {
      MissionResult r = route(k, layer);
      if (r.outcome.plan || layer == layer_of[k]) result.missions[k] = std::move(r);  // the failure at its own layer stands
      if (result.missions[k].outcome.plan) break;
    }
    result.missions[k].coarse_sequence = coarse[k];
    result.missions[k].priority = priority_of[k];
    result.missions[k].assigned_layer_m = layer_of[k];
  }
  return result;
}

MissionsPlan plan_missions(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, const LegStoreOptions& store) {
  ScenarioPlanner planner(scenario, world, ends, store);
  MissionsPlan plan = planner.plan_isolated();
  planner.save_legs();
  return plan;
}

}  // namespace hp
