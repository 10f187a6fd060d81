#include "fleet_benchmark.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <tuple>

#include <nlohmann/json.hpp>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/parallel.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/planning/fleet_planner.h"
#include "hangarplan/planning/fleet_timeline.h"
#include "hangarplan/planning/planner_registry.h"
#include "bench_support.h"
#include "planner_benchmark.h"
#include "table.h"

namespace hp {
namespace {

struct Outcome {
  MissionsPlan plan;
  FleetTimeline timeline;
  std::vector<double> delay_s;
  FleetStats stats;  // the fleet planner's (none for the isolated plan)
};

struct MethodFigures {
  std::string method;
  std::size_t planned = 0;
  std::size_t pad_conflicts = 0, separation_conflicts = 0;
  double total_delay_s = 0.0, mean_delay_s = 0.0, max_delay_s = 0.0;
  double makespan_s = 0.0;  // first release to last landing at a goal
  double common_delay_s = 0.0;  // total delay of the missions every method planned
  std::vector<double> times_s;
  FleetStats stats;
};

MethodFigures figures(const std::string& method, const Scenario& s, const World& world, const Outcome& o, std::vector<double> times_s) {
  MethodFigures f;
  f.method = method;
  f.times_s = std::move(times_s);
  f.stats = o.stats;
  for (const FleetViolation& v : check_fleet(fleet_input(s, world.hangars(), o.plan, o.timeline)))
    (v.kind == FleetViolation::Kind::separation ? f.separation_conflicts : f.pad_conflicts)++;
  double first_release = 0.0, last_landing = 0.0;
  bool any = false;
  for (std::size_t k = 0; k < o.plan.missions.size(); ++k) {
    if (!o.plan.missions[k].outcome.plan) continue;
    ++f.planned;
    f.total_delay_s += o.delay_s[k];
    f.max_delay_s = std::max(f.max_delay_s, o.delay_s[k]);
    const double landed = o.timeline.missions[k]->leg_times_s.back().back();
    first_release = any ? std::min(first_release, s.missions[k].release_s) : s.missions[k].release_s;
    last_landing = any ? std::max(last_landing, landed) : landed;
    any = true;
  }
  f.mean_delay_s = f.planned ? f.total_delay_s / static_cast<double>(f.planned) : 0.0;
  f.makespan_s = last_landing - first_release;
  return f;
}

// The fleet's routes against the exact optimum, leg by leg: each distinct leg (layer, hangars) the
// plan flies, its horizontal path against the optimal planner's between the same hangars at the same
// layer (legs on every core; the optimum of a leg depends on nothing else).
struct AgainstOptimum {
  std::size_t legs = 0;
  double median_ratio = 0.0, max_ratio = 0.0;
  std::string worst;  // "H3->H9 at 30 m: 812.4 m against 801.0 m"
};

AgainstOptimum against_optimum(const World& world, const MissionsPlan& plan) {
  std::map<std::tuple<int, int, int>, std::vector<Vec2>> flown;
  for (const MissionResult& m : plan.missions)
    if (m.outcome.plan)
      for (const PlannedLeg& leg : m.outcome.plan->legs) {
        std::vector<Vec2> xy;
        for (const Vec3& w : leg.waypoints_m)
          if (xy.empty() || !(xy.back() == Vec2{w.x, w.y})) xy.push_back({w.x, w.y});  // the climbs and descents are vertical
        flown.emplace(std::tuple{m.outcome.plan->layer_m, leg.from, leg.to}, std::move(xy));
      }
  const std::vector<std::pair<std::tuple<int, int, int>, std::vector<Vec2>>> legs(flown.begin(), flown.end());
  std::vector<double> optimum_m(legs.size(), 0.0);
  const auto layers = world.layers();
  parallel_for(legs.size(), 0, [&](std::size_t k) {
    const auto& [key, path] = legs[k];
    const auto planner = make_planner(PlannerKind::optimal, *layers.at(std::get<0>(key)), {});
    const LegSolution best = planner->solve({path.front(), path.back(), 0}, Termination(std::size_t{1} << 40, 3600.0));
    optimum_m[k] = best.solved ? best.length_m : 0.0;
  });
  AgainstOptimum out;
  std::vector<double> ratios;
  for (std::size_t k = 0; k < legs.size(); ++k) {
    if (optimum_m[k] <= 0.0) continue;  // a hop of no length, or one the exact planner cannot fly (not flown then either)
    const double length = polyline_length(legs[k].second), ratio = length / optimum_m[k];
    ratios.push_back(ratio);
    if (ratio > out.max_ratio) {
      out.max_ratio = ratio;
      const auto& [layer, from, to] = legs[k].first;
      out.worst = world.hangars()[from].id + "->" + world.hangars()[to].id + " at " + std::to_string(layer) + " m: " + fixed(length, 1) +
                  " m against " + fixed(optimum_m[k], 1) + " m";
    }
  }
  out.legs = ratios.size();
  out.median_ratio = ratios.empty() ? 0.0 : median(ratios);
  return out;
}

// A fresh folder for one benchmark's leg store, removed after.
class LegStoreFolder {
 public:
  LegStoreFolder() : path_(std::filesystem::temp_directory_path() / ("hangarbench-legs-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
  }
  ~LegStoreFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

int run_fleet_benchmark(const std::string& file, int repeats, const std::string& json_file, const std::string& warm_cache_dir, std::ostream& out) {
  const Scenario scenario = load_scenario(file);
  WorldBuildOptions build;
  build.cache_dir = default_voxel_cache_dir();
  const double t0 = now_s();
  const BuiltWorld built = build_world(scenario, build, silent_diagnostics());
  const double world_s = now_s() - t0;
  const World& world = *built.world;
  const LegStoreFolder leg_store;
  const bool warm = !warm_cache_dir.empty();
  LegStoreOptions warm_legs;
  warm_legs.cache_dir = warm_cache_dir;

  std::vector<std::pair<std::string, std::function<Outcome()>>> methods{
      {"isolated",
       [&] {
         MissionsPlan plan = plan_missions(scenario, world, built.mission_ends, warm_legs);
         FleetTimeline timeline = isolated_timeline(scenario, world, plan);
         return Outcome{std::move(plan), std::move(timeline), std::vector<double>(scenario.missions.size(), 0.0), {}};
       }},
      {"ground-delay",
       [&] {
         FleetPlanOptions options;
         options.ground_delay = true;
         options.legs = warm_legs;
         FleetPlan p = plan_fleet(scenario, world, built.mission_ends, options);
         return Outcome{std::move(p.plan), std::move(p.timeline), std::move(p.delay_s), p.stats};
       }}};
  if (!warm)
    methods.emplace_back("fleet", [&] {
      FleetPlan p = plan_fleet(scenario, world, built.mission_ends);
      return Outcome{std::move(p.plan), std::move(p.timeline), std::move(p.delay_s), p.stats};
    });
  methods.emplace_back("fleet, legs stored", [&] {
    FleetPlanOptions options;
    options.legs = warm ? warm_legs : LegStoreOptions{leg_store.path().string()};
    FleetPlan p = plan_fleet(scenario, world, built.mission_ends, options);
    return Outcome{std::move(p.plan), std::move(p.timeline), std::move(p.delay_s), p.stats};
  });

  std::vector<MethodFigures> results;
  std::vector<Outcome> outcomes;
  for (const auto& [name, plan] : methods) {
    std::vector<double> times;
    std::optional<Outcome> last;
    // Warm: the leg store filled by a run before the timed ones (a world without a content key, as a
    // mesh world without a voxel cache, has no store: those runs are cold too).
    if (name == "fleet, legs stored" && !warm) plan();
    for (int r = 0; r < repeats; ++r) {
      const double start = now_s();
      last = plan();
      times.push_back(now_s() - start);
    }
    results.push_back(figures(name, scenario, world, *last, std::move(times)));
    outcomes.push_back(std::move(*last));
  }

  // Totals compare fairly only over the same missions: those every method planned.
  for (std::size_t k = 0; k < scenario.missions.size(); ++k)
    if (std::all_of(outcomes.begin(), outcomes.end(), [&](const Outcome& o) { return o.plan.missions[k].outcome.plan.has_value(); }))
      for (std::size_t m = 0; m < results.size(); ++m) results[m].common_delay_s += outcomes[m].delay_s[k];

  const double isolated_s = median(results[0].times_s);
  Table table({"method", "planned", "pad conflicts", "separation conflicts", "mean delay min", "max delay min", "total delay min",
               "total delay min, missions all planned",
               "makespan h", "planning s (median)", "time / isolated", "legs planned / reused", "passes"});
  nlohmann::ordered_json methods_json = nlohmann::ordered_json::array();
  for (const MethodFigures& f : results) {
    const double t = median(f.times_s);
    table.add_row({f.method, std::to_string(f.planned) + "/" + std::to_string(scenario.missions.size()), std::to_string(f.pad_conflicts),
                   std::to_string(f.separation_conflicts), fixed(f.mean_delay_s / 60.0, 1), fixed(f.max_delay_s / 60.0, 1),
                   fixed(f.total_delay_s / 60.0, 1), fixed(f.common_delay_s / 60.0, 1), fixed(f.makespan_s / 3600.0, 2), fixed(t, 3), fixed(t / isolated_s, 2),
                   f.stats.passes ? std::to_string(f.stats.legs_planned) + " / " + std::to_string(f.stats.legs_reused) : "",
                   f.stats.passes ? std::to_string(f.stats.passes) : ""});
    methods_json.push_back({{"method", f.method},
                            {"missions_planned", f.planned},
                            {"pad_conflicts", f.pad_conflicts},
                            {"separation_conflicts", f.separation_conflicts},
                            {"mean_delay_s", f.mean_delay_s},
                            {"max_delay_s", f.max_delay_s},
                            {"total_delay_s", f.total_delay_s},
                            {"total_delay_s_of_missions_all_planned", f.common_delay_s},
                            {"makespan_s", f.makespan_s},
                            {"planning_time_median_s", t},
                            {"planning_times_s", f.times_s},
                            {"time_over_isolated", t / isolated_s},
                            {"legs_planned", f.stats.legs_planned},
                            {"legs_reused", f.stats.legs_reused},
                            {"passes", f.stats.passes},
                            {"search_expansions", f.stats.expansions},
                            {"searches", f.stats.searches},
                            {"searches_unproven", f.stats.searches_unproven},
                            {"routes_kept", f.stats.routes_kept}});
  }
  out << "Fleet of " << scenario.missions.size() << " missions in " << file << " (" << world.hangars().size() << " hangars, world built in "
      << fixed(world_s, 2) << " s), " << repeats << " run(s) each; delays against each mission planned alone\n\n"
      << table.markdown();
  // The fleet's routes (planned by the scenario's planner; the last row's, the same plan warm or cold)
  // against the exact optimum; not for a network run warm, whose legs would be planned exactly anew.
  std::optional<AgainstOptimum> optimum;
  if (!warm) optimum = against_optimum(world, outcomes.back().plan);
  if (optimum)
    out << "\nfleet legs against the exact optimum (horizontal length): " << optimum->legs << " legs, median " << fixed(optimum->median_ratio, 4)
        << ", max " << fixed(optimum->max_ratio, 4) << (optimum->worst.empty() ? "" : " (" + optimum->worst + ")") << "\n";
  if (!json_file.empty()) {
    nlohmann::ordered_json doc;
    doc["experiment"] = {{"scenario", file},           {"missions", scenario.missions.size()}, {"hangars", world.hangars().size()},
                         {"runs", repeats},            {"world_build_s", world_s},
                         {"separation_m", scenario.fleet.rules.separation_m}, {"vertical_separation_m", scenario.fleet.rules.vertical_separation_m}};
    doc["methods"] = methods_json;
    if (optimum)
      doc["fleet_legs_against_optimum"] = {{"legs", optimum->legs}, {"median_ratio", optimum->median_ratio}, {"max_ratio", optimum->max_ratio},
                                           {"worst", optimum->worst}};
    write_file_atomically(json_file, doc.dump(1) + "\n");
    out << "wrote " << json_file << "\n";
  }
  return 0;
}

}  // namespace hp
