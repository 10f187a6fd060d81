#include "scale_benchmark.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/memory_budget.h"
#include "hangarplan/geometry/text_format.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "hangarplan/planning/pipeline.h"
#include "bench_support.h"
#include "mosaic_command.h"

namespace hp {

int run_scale_benchmark_one(int size_km, const ScaleBenchmarkOptions& options, std::ostream& out) {
  const std::filesystem::path mosaic = options.mosaic_dir;
  const Scenario scenario = load_scenario((mosaic / "mosaic.json").string());
  // This process's own cache (the budgets' runs of one mosaic must not share one), removed after.
  const std::filesystem::path dir = mosaic / ("cache-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const double budget_gib = options.max_memory_gib.front();
  WorldBuildOptions build;
  build.cache_dir = dir.string();
  build.max_memory_bytes = static_cast<std::uint64_t>(budget_gib * (1 << 30));
  const double km2 = size_km * size_km;

  // Cold: every tile voxelized (both cores), the layers, the hangars.
  StageClock cold;
  double t0 = now_s();
  std::size_t nodes = 0, tiles = 0, triangles = 0;
  try {
    const BuiltWorld world = build_world(scenario, build, cold);
    const MeshPlanWorld& mesh = *world.mesh;
    nodes = mesh.stats().octree_nodes;
    tiles = mesh.stats().tiles;
    triangles = mesh.imported().report.triangles;
  } catch (const InputError& e) {
    // The budget below what the world keeps whole: said before the world is built.
    out << nlohmann::ordered_json{{"area_km2", km2}, {"max_memory_gib", budget_gib}, {"refused", e.what()}, {"peak_rss_mb", peak_rss_mb()}}.dump() << "\n";
    std::filesystem::remove_all(dir);
    return 0;
  }
  const double cold_s = now_s() - t0;
  const double cold_peak_mb = peak_rss_mb();

  // Warm: the whole plan of the 20 missions as a fleet, tiles from the cache, from a fresh start each
  // time (the same plan and the same tile loads; the times differ by some 20 %): the median run.
  std::vector<std::pair<double, StageClock>> warm_runs;
  std::optional<ScenarioPlan> plan;
  for (int run = 0; run < std::max(1, options.warm_runs); ++run) {
    plan.reset();
    StageClock clock;
    t0 = now_s();
    plan.emplace(plan_scenario(scenario, build, clock, FleetMode::fleet));
    warm_runs.emplace_back(now_s() - t0, clock);
  }
  std::vector<double> warm_times;
  for (const auto& [s, clock] : warm_runs) warm_times.push_back(s);
  std::sort(warm_runs.begin(), warm_runs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const auto& [warm_s, warm] = warm_runs[warm_runs.size() / 2];
  std::size_t planned = 0;
  for (const MissionResult& m : plan->plan.missions) planned += m.outcome.plan.has_value();
  const MeshPlanWorld& world = *plan->built.mesh;
  const SceneTilesStats after_plan = world.tiles().stats();  // before the capsule checks below load tiles of their own

  // Capsule checks of 5 m segments on the layers (at the height each is flown at there): drawn over
  // the whole city (the worst case for the tiles: a near-wall piece needs its tile's octree, loaded
  // if evicted), and within the 1 km2 at the city's centre (what the checks along one leg see, once
  // its tiles are loaded: one untimed pass first). 200 000 drawn first, then checked in turn for
  // about 3 s each.
  const Rect area = world.layers().begin()->second->bounds();
  const Vec2 middle{0.5 * (area.min.x + area.max.x), 0.5 * (area.min.y + area.max.y)};
  auto checks_per_s = [&](const Rect& where, bool warm_up, double* hit_share) {
    Rng rng(1);
    std::vector<std::pair<Vec3, Vec3>> segments;
    for (int k = 0; k < 200000; ++k) {
      const int h = scenario.layers_m[rng.below(scenario.layers_m.size())];
      const Vec2 xy{where.min.x + rng.uniform() * where.width(), where.min.y + rng.uniform() * where.height()};
      const double z = world.layer_height(h, xy), angle = 2 * M_PI * rng.uniform();
      segments.push_back({{xy.x, xy.y, z}, {xy.x + 5.0 * std::cos(angle), xy.y + 5.0 * std::sin(angle), z}});
    }
    if (warm_up)
      for (const auto& [a, b] : segments) world.tiles().capsule_hits(a, b, world.clearance_m());
    std::size_t checks = 0, hits = 0;
    const double c0 = now_s();
    while (now_s() - c0 < 3.0)
      for (int k = 0; k < 1000; ++k, ++checks) {
        const auto& [a, b] = segments[checks % segments.size()];
        hits += world.tiles().capsule_hits(a, b, world.clearance_m());
      }
    *hit_share = static_cast<double>(hits) / checks;
    return checks / (now_s() - c0);
  };
  double hit_share = 0.0, local_hit_share = 0.0;
  const double local_per_s = checks_per_s({middle - Vec2{500.0, 500.0}, middle + Vec2{500.0, 500.0}}, true, &local_hit_share);
  const double city_per_s = checks_per_s(area, false, &hit_share);
  std::uint64_t whole_bytes = 0;
  nlohmann::ordered_json whole_parts = nlohmann::ordered_json::object();
  for (const MemoryPart& part : world.stats().memory) {
    whole_bytes += part.bytes;
    whole_parts[part.name] = part.bytes / 1e6;
  }
  const double budget_mb = budget_gib * (1 << 30) / 1e6;
  nlohmann::ordered_json j = {{"area_km2", km2},
                              {"max_memory_gib", budget_gib},
                              {"triangles", triangles},
                              {"tiles", tiles},
                              {"octree_nodes", nodes},
                              {"cold_build_s", cold_s},
                              {"cold_stages_s", {{"import", cold[BuildStage::import]}, {"ground", cold[BuildStage::ground]}, {"voxelize", cold[BuildStage::voxelize]}, {"layers", cold[BuildStage::layers]}}},
                              {"cold_peak_rss_mb", cold_peak_mb},
                              {"warm_plan_20_missions_s", warm_s},
                              {"warm_plan_runs_s", warm_times},
                              {"warm_stages_s",
                               {{"import", warm[BuildStage::import]},
                                {"ground", warm[BuildStage::ground]},
                                {"tile_indexes", warm[BuildStage::voxel_cache_load]},
                                {"layers", warm[BuildStage::layers]},
                                {"hangars", warm[BuildStage::hangars]},
                                {"missions", warm_s - warm.total()}}},
                              // A warm start reads every tile's index (one load each), then octrees as FCL asks.
                              {"octrees_loaded_warm", after_plan.loaded - tiles},
                              {"missions_planned", planned},
                              {"hangars", world.hangars().size()},
                              {"evicted_tiles_warm", after_plan.evicted},
                              {"capsule_checks_5m_per_s", city_per_s},
                              {"capsule_hit_share", hit_share},
                              {"capsule_checks_5m_per_s_in_1km2", local_per_s},
                              {"capsule_hit_share_in_1km2", local_hit_share},
                              {"voxel_index_mb", world.tiles().index_bytes() / 1e6},
                              {"resident_tiles_peak_mb", after_plan.peak_resident_bytes / 1e6},
                              {"tiles_held_peak_mb", after_plan.peak_held_bytes / 1e6},
                              {"kept_whole_mb", whole_bytes / 1e6},
                              {"kept_whole_parts_mb", whole_parts},
                              {"peak_rss_mb", peak_rss_mb()},
                              {"cold_peak_rss_over_budget", cold_peak_mb / budget_mb},
                              {"peak_rss_over_budget", peak_rss_mb() / budget_mb},
                              {"per_km2", {{"triangles", triangles / km2}, {"octree_nodes", nodes / km2}, {"cold_build_s", cold_s / km2},
                                           {"warm_plan_s", warm_s / km2}}}};
  out << j.dump() << "\n";
  std::filesystem::remove_all(dir);
  return 0;
}

int run_scale_benchmark(const std::string& argv0, const ScaleBenchmarkOptions& options, std::ostream& out, std::ostream& err) {
  nlohmann::ordered_json sizes = nlohmann::ordered_json::array();
  for (int km : options.sizes_km) {
    // This process's own folder (two benchmarks at once must not share one), removed after.
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("hangarplan-scale-" + std::to_string(km) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    MosaicOptions mosaic;
    mosaic.size_m = km * 1000.0;
    mosaic.dir = dir.string();
    mosaic.data = options.data;
    write_mosaic(mosaic, silent_diagnostics());
    for (double gib : options.max_memory_gib) {
      const std::string command = argv0 + " --mesh-scale-one " + std::to_string(km) + " --mosaic-dir '" + dir.string() + "' --max-memory " +
                                  formatted("%g", gib) + " --warm-runs " + std::to_string(options.warm_runs);
      const std::string text = output_of(command);
      try {
        sizes.push_back(nlohmann::ordered_json::parse(text));
      } catch (const nlohmann::json::exception&) {
        std::filesystem::remove_all(dir);
        throw std::runtime_error("the " + std::to_string(km) + " km run printed no figures: " + text);
      }
    }
    std::filesystem::remove_all(dir);
  }
  std::vector<const nlohmann::ordered_json*> planned;
  for (const auto& s : sizes)
    if (!s.contains("refused")) planned.push_back(&s);
  nlohmann::ordered_json j = {{"benchmark", "mesh-scale"}, {"max_memory_gib", options.max_memory_gib}, {"sizes", sizes}};
  if (!planned.empty()) {
    const auto& first = planned.front()->at("per_km2");
    const auto& last = planned.back()->at("per_km2");
    j["growth_per_km2_largest_over_smallest"] = {{"cold_build_s", last.at("cold_build_s").get<double>() / first.at("cold_build_s").get<double>()},
                                                 {"warm_plan_s", last.at("warm_plan_s").get<double>() / first.at("warm_plan_s").get<double>()},
                                                 {"octree_nodes", last.at("octree_nodes").get<double>() / first.at("octree_nodes").get<double>()}};
  }
  out << j.dump(1) << "\n";
  err << "| km² | --max-memory GiB | triangles | tiles | octree nodes | cold build s | kept whole MB | peak RSS MB (cold / all) | peak RSS / budget "
         "| warm plan 20 missions s (of it: tile indexes, hangars, missions) | octrees loaded warm | capsule checks/s, 5 m: in 1 km² / over the city |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : sizes) {
    if (s.contains("refused")) {
      const std::string why = s.at("refused").get<std::string>();
      const std::size_t give = why.find("give --max-memory");
      err << formatted("| %.0f | %g | refused before the build: %s |\n", s.at("area_km2").get<double>(), s.at("max_memory_gib").get<double>(),
                       give == std::string::npos ? why.c_str() : why.substr(give, why.find(' ', give + 18) - give).c_str());
      continue;
    }
    const auto& stages = s.at("warm_stages_s");
    err << formatted("| %.0f | %g | %zu | %zu | %zu | %.1f | %.0f | %.0f / %.0f | %.2f | %.1f (%.1f, %.1f, %.1f) | %zu | %.0f / %.0f |\n",
                     s.at("area_km2").get<double>(), s.at("max_memory_gib").get<double>(), s.at("triangles").get<std::size_t>(),
                     s.at("tiles").get<std::size_t>(), s.at("octree_nodes").get<std::size_t>(), s.at("cold_build_s").get<double>(),
                     s.at("kept_whole_mb").get<double>(), s.at("cold_peak_rss_mb").get<double>(), s.at("peak_rss_mb").get<double>(),
                     s.at("peak_rss_over_budget").get<double>(), s.at("warm_plan_20_missions_s").get<double>(), stages.at("tile_indexes").get<double>(),
                     stages.at("hangars").get<double>(), stages.at("missions").get<double>(), s.at("octrees_loaded_warm").get<std::size_t>(),
                     s.at("capsule_checks_5m_per_s_in_1km2").get<double>(), s.at("capsule_checks_5m_per_s").get<double>());
  }
  return 0;
}

}  // namespace hp
