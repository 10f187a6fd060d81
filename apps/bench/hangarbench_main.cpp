// hangarbench: the paper's Table 5 for any scenario and mission: every leg of the mission's hangar
// sequence planned N times per planner, against the exact optimum. Prints a Markdown table, writes
// JSON with OMPL benchmark-log field names ("time", "solution length", "solved"). --mesh-timings,
// --fleet, --cityjson and --viewer are the mesh pipeline's, the fleet planner's, the CityJSON import's and the
// HTML viewer's.

#include <iostream>
#include <map>

#include <filesystem>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/planning/hangar_graph.h"
#include "hangarplan/planning/leg_path.h"
#include "hangarplan/planning/optimal_planner.h"
#include "hangarplan/planning/pipeline.h"
#include "hangarplan/planning/planner_registry.h"
#include "cityjson_benchmark.h"
#include "scale_benchmark.h"
#include "viewer_benchmark.h"
#include "fleet_benchmark.h"
#include "store_benchmark.h"
#include "huge_page_heap.h"
#include "mesh_benchmark.h"
#include "ompl_planner.h"
#include "planner_benchmark.h"
#include "table.h"

using namespace hp;

namespace {

struct Options {
  std::string scenario = "data/scenarios/paper.json";
  std::string mission = "3";
  int layer_m = 30;
  std::vector<std::string> planners{"irrt", "irrt-paper", "rrt", "rrtstar", "optimal", "ompl-rrt", "ompl-rrtstar",
                                    "ompl-informed-rrtstar", "ompl-bitstar"};
  int runs = 100;
  std::uint64_t seed = 1;
  std::string json;
  double ompl_time_s = 0.0;  // 0: IRRT's median time per leg
  std::size_t iterations = 200000;
  bool mesh_timings = false;
  std::string fleet;  // a scenario: the fleet comparison
  std::string fleet_warm;  // with fleet: the cache folder whose leg store every method reads
  StoreBenchmarkOptions store;  // --store SCENARIO: booking into a reservation store
  std::string cityjson;  // a CityJSON file: the import's timings
  std::string viewer;    // a plan.json: its HTML viewer's size and first frame in Chromium
  int tiles = 1;
  bool mesh_scale = false;
  int mesh_scale_one = 0;  // the child of --mesh-scale: one size
  hp::ScaleBenchmarkOptions scale;
};

nlohmann::ordered_json summary_json(const PlannerSummary& s) {
  return {{"planner", s.planner},
          {"runs", s.runs},
          {"success rate", s.success_rate},
          {"mean time", s.mean_time_s},
          {"median time", s.median_time_s},
          {"median leg time", s.median_leg_time_s},
          {"mean solution length km", s.mean_length_km},
          {"solution length variance km2", s.length_variance_km2},
          {"longest leg km", s.longest_leg_km},
          {"legs over range", s.legs_over_range},
          {"runs with a leg over range", s.runs_over_range},
          {"mean ratio to optimum", s.mean_ratio_to_optimum}};
}

int run(const Options& o) {
  const Scenario scenario = load_scenario(o.scenario);
  WorldBuildOptions build;
  build.cache_dir = default_voxel_cache_dir();
  const BuiltWorld built = build_world(scenario, build, silent_diagnostics());
  const World& world = *built.world;
  std::size_t mission = scenario.missions.size();
  for (std::size_t k = 0; k < scenario.missions.size(); ++k)
    if (scenario.missions[k].id == o.mission) mission = k;
  if (mission == scenario.missions.size()) throw InputError(o.scenario, "--mission", "no mission with id \"" + o.mission + "\"");
  if (std::find(scenario.layers_m.begin(), scenario.layers_m.end(), o.layer_m) == scenario.layers_m.end())
    throw InputError(o.scenario, "--layer", "not one of the scenario's layers");
  for (const std::string& p : o.planners)
    if (!parse_planner(p) && !is_ompl_planner(p)) throw InputError("--planners", p, "unknown planner");

  const LayerSpace& space = *world.layers().at(o.layer_m);
  const HangarGraph graph(world.hangars(), scenario.drone.charge_range_m());
  const auto sequence = hangar_astar(graph, built.mission_ends[mission].start, built.mission_ends[mission].goal);
  if (!sequence) throw InfeasibleError("mission " + o.mission + " of " + o.scenario + " has no hangar chain within the charge range");
  std::vector<BenchLeg> legs;
  for (std::size_t k = 0; k + 1 < sequence->size(); ++k) {
    const Hangar& a = world.hangars()[(*sequence)[k]];
    const Hangar& b = world.hangars()[(*sequence)[k + 1]];
    legs.push_back({a.id, b.id, a.xy(), b.xy(), a.position_m.z, b.position_m.z});
  }

  // The optimum of every leg (deterministic, once).
  double optimum_m = 0.0;
  std::vector<double> optimum_legs;
  OptimalPlanner optimal(space);
  for (const BenchLeg& leg : legs) {
    const LegSolution s = optimal.solve({leg.start, leg.goal, 0}, Termination(o.iterations * 100, 600.0));
    optimum_legs.push_back(polyline_length(leg_waypoints(s.path, leg.start_z_m, leg.goal_z_m, space)));
    optimum_m += optimum_legs.back();
  }
  // A leg longer than this is a failed leg, as in the plan (the range less any reserve).
  const double range_m = scenario.drone.range_m() * (1.0 - scenario.charging.reserve_soc);
  const PlannerParams params = scenario.planner.params;
  seed_ompl(static_cast<std::uint32_t>(o.seed));

  std::map<std::string, std::vector<MissionRun>> results;
  // Our planners stop on their iteration budget (the clock, 60 s, is a safety net); OMPL's on the clock.
  // Progress is one updating line on a terminal, and nothing in a log.
  const bool terminal = ::isatty(2) != 0;
  auto run_one = [&](const std::string& name, const PlannerMaker& make, double time_cap_s = 60.0) {
    results[name] = run_planner(space, legs, make, o.runs, o.seed, o.iterations, time_cap_s, range_m, [&](int r) {
      if (terminal) std::cerr << "\r" << name << ": run " << r << "/" << o.runs << std::flush;
    });
    if (terminal) std::cerr << "\r\033[K" << std::flush;
  };
  double ompl_budget = o.ompl_time_s;
  for (const std::string& name : o.planners) {
    if (is_ompl_planner(name)) {
      if (ompl_budget <= 0.0) {
        if (!results.count("irrt")) run_one("irrt", [&](const LayerSpace& s) { return make_planner(PlannerKind::irrt, s, params); });
        ompl_budget = summarise("irrt", results["irrt"], range_m, optimum_m).median_leg_time_s;
      }
      run_one(name, [&](const LayerSpace& s) { return make_ompl_planner(name, s); }, ompl_budget);
    } else if (!results.count(name)) {
      run_one(name, [&](const LayerSpace& s) { return make_planner(*parse_planner(name), s, params); });
    }
  }

  Table table({"planner", "mean time ms", "median time ms", "mean length km", "variance km²", "longest leg km",
               "legs > d_max", "runs with a leg > d_max", "success", "length / optimum"});
  nlohmann::ordered_json planners = nlohmann::ordered_json::array();
  for (const std::string& name : o.planners) {
    const PlannerSummary s = summarise(name, results[name], range_m, optimum_m);
    table.add_row({name, fixed(1000 * s.mean_time_s, 2), fixed(1000 * s.median_time_s, 2), fixed(s.mean_length_km, 2),
                   fixed(s.length_variance_km2, 4), fixed(s.longest_leg_km, 2), std::to_string(s.legs_over_range),
                   std::to_string(s.runs_over_range), fixed(100 * s.success_rate, 0) + " %",
                   s.success_rate > 0 ? fixed(s.mean_ratio_to_optimum, 4) : "-"});
    nlohmann::ordered_json runs = nlohmann::ordered_json::array();
    for (const MissionRun& r : results[name]) {
      nlohmann::ordered_json leg_runs = nlohmann::ordered_json::array();
      for (const LegRun& l : r.legs) leg_runs.push_back({{"time", l.time_s}, {"solution length", l.length_m}, {"solved", l.solved}});
      runs.push_back({{"seed", r.seed}, {"time", r.time_s()}, {"solution length", r.length_m()}, {"solved", r.solved()},
                      {"legs", leg_runs}});
    }
    planners.push_back({{"name", name}, {"summary", summary_json(s)}, {"runs", runs}});
  }

  std::cout << "Mission " << o.mission << " of " << o.scenario << " at " << o.layer_m << " m: " << legs.size()
            << " legs, optimum " << fixed(optimum_m / 1000.0, 2) << " km, " << o.runs << " runs per planner";
  if (ompl_budget > 0.0) std::cout << ", OMPL budget " << fixed(ompl_budget * 1000.0, 3) << " ms per leg";
  std::cout << "\n\n" << table.markdown();

  if (!o.json.empty()) {
    nlohmann::ordered_json doc;
    nlohmann::ordered_json leg_list = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < legs.size(); ++k)
      leg_list.push_back({{"from", legs[k].from}, {"to", legs[k].to}, {"optimum_m", optimum_legs[k]}});
    doc["experiment"] = {{"scenario", o.scenario}, {"mission", o.mission}, {"layer_m", o.layer_m}, {"runs", o.runs},
                         {"seed", o.seed},         {"range_m", range_m},   {"optimum_m", optimum_m},
                         {"ompl_budget_per_leg_s", ompl_budget}, {"legs", leg_list}};
    doc["planners"] = planners;
    write_file_atomically(o.json, doc.dump(1) + "\n");
    std::cout << "wrote " << o.json << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  hp::restart_with_huge_page_heap(argv);
  CLI::App app{"hangarbench: leg planners on one mission, against the optimum (the paper's Table 5)"};
  Options o;
  app.add_option("--scenario", o.scenario, "scenario.json")->capture_default_str();
  app.add_option("--mission", o.mission, "mission id")->capture_default_str();
  app.add_option("--layer", o.layer_m, "layer (m); Table 5 uses 30 m")->capture_default_str();
  app.add_option("--planners", o.planners, "comma separated")->delimiter(',');
  app.add_option("--runs", o.runs, "runs per planner (distinct seeds)")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--seed", o.seed, "seed of the first run")->capture_default_str();
  app.add_option("--json", o.json, "write the per-run results here");
  app.add_option("--ompl-time-s", o.ompl_time_s, "OMPL time budget per leg (default: IRRT's median per leg)");
  app.add_option("--iterations", o.iterations, "iteration budget per leg of our planners")->capture_default_str();
  app.add_flag("--mesh-timings", o.mesh_timings, "time the mesh pipeline on --scenario (a mesh scenario) and print JSON");
  app.add_option("--fleet", o.fleet,
                 "SCENARIO: its missions planned alone, with the ground-delay baseline and as a fleet, side by side (--runs, at most 5, "
                 "repeats; --json writes the figures)");
  app.add_option("--fleet-warm", o.fleet_warm,
                 "with --fleet: every method reads its legs from this cache folder's leg store (a plan of the scenario filled it), none "
                 "plans legs anew: no cold fleet row");
  app.add_option("--store", o.store.scenario,
                 "SCENARIO: its missions as orders booked into a reservation store: in one call, one more at a time (in process and by the "
                 "CLI), by one booker and by two at once (--runs, at most 5; --json writes the figures)");
  app.add_option("--orders", o.store.orders, "with --store: orders booked one at a time")->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--postgres", o.store.postgres, "with --store: also on PostgreSQL, making databases on this server (a URI to its postgres database)");
  app.add_option("--cityjson", o.cityjson, "FILE: time the CityJSON import of it (and of a copy tiled --tiles times) and print JSON");
  app.add_option("--viewer", o.viewer, "PLAN.json: export its HTML viewer and time its first frame in headless Chromium; prints JSON");
  app.add_flag("--mesh-scale", o.mesh_scale,
               "the NYC mosaic at --sizes-km (1, 2, 4, 10: 1 to 100 km2), a process each: cold build, warm plan of 20 missions, peak "
               "memory, capsule checks; JSON on stdout, a Markdown table on stderr");
  app.add_option("--sizes-km", o.scale.sizes_km, "with --mesh-scale: the mosaic's sides in km")->delimiter(',');
  app.add_option("--data", o.scale.data, "with --mesh-scale: the city data folder (default $HANGARPLAN_CITY_DATA, else ../shared/data/cities)");
  app.add_option("--max-memory", o.scale.max_memory_gib, "with --mesh-scale: the whole process's budgets in GiB, each size under each")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--warm-runs", o.scale.warm_runs, "with --mesh-scale: warm plans per size (the median is reported)")->capture_default_str()->check(CLI::Range(1, 100));
  app.add_option("--mesh-scale-one", o.mesh_scale_one, "one size of --mesh-scale (what it runs in a child)")->group("");
  app.add_option("--mosaic-dir", o.scale.mosaic_dir, "with --mesh-scale-one: the folder its parent wrote the mosaic in")->group("");
  app.add_option("--tiles", o.tiles, "with --cityjson: copies side by side in the tiled file")->check(CLI::Range(1, 10000));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (o.mesh_scale_one > 0) return run_scale_benchmark_one(o.mesh_scale_one, o.scale, std::cout);
    if (o.mesh_scale) return run_scale_benchmark(std::filesystem::read_symlink("/proc/self/exe").string(), o.scale, std::cout, std::cerr);
    if (o.mesh_timings) return run_mesh_benchmark(o.scenario, std::min(o.runs, 5), std::cout);
    if (!o.cityjson.empty()) return run_cityjson_benchmark(o.cityjson, o.tiles, std::min(o.runs, 5), std::cout);
    if (!o.viewer.empty()) return run_viewer_benchmark(o.viewer, std::min(o.runs, 10), std::cout);
    if (!o.fleet.empty()) return run_fleet_benchmark(o.fleet, std::min(o.runs, 5), o.json, o.fleet_warm, std::cout);
    if (!o.store.scenario.empty()) {
      o.store.runs = std::min(o.runs, 5);
      o.store.json = o.json;
      const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
      return run_store_benchmark(o.store, (self.parent_path() / "hangarplan").string(), std::cout);
    }
    return run(o);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const InfeasibleError& e) {
    std::cerr << "infeasible: " << e.what() << "\n";
    return 1;
  } catch (const OutputError& e) {
    std::cerr << "error: cannot write the output: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
}
