#include "mesh_benchmark.h"

#include <sys/resource.h>

#include <chrono>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "hangarplan/planning/pipeline.h"
#include "bench_support.h"
#include "planner_benchmark.h"

namespace hp {

int run_mesh_benchmark(const std::string& file, int repeats, std::ostream& out) {
  const Scenario scenario = load_scenario(file);
  if (!scenario.mesh()) throw InputError(file, "world.kind", "--mesh-timings needs a mesh scenario");
  const std::string cache = (std::filesystem::temp_directory_path() / "hangarplan-bench-cache").string();
  std::vector<double> build, reload, ready, plan_s;
  nlohmann::ordered_json checks = nlohmann::ordered_json::array();
  std::size_t triangles = 0, nodes = 0;
  for (int r = 0; r < repeats; ++r) {
    std::filesystem::remove_all(cache);
    WorldBuildOptions options;
    options.cache_dir = cache;
    // Import and voxelize (a cold cache), then the same from the cache; up to the octree, then ready to plan.
    StageClock fresh_times, cached_times;  // up to the octree: every stage but the layers and the hangars
    double t0 = now_s();
    const BuiltWorld fresh_world = build_world(scenario, options, fresh_times);
    const MeshPlanWorld& fresh = *fresh_world.mesh;
    triangles = fresh.imported().report.triangles;
    nodes = fresh.stats().octree_nodes;
    t0 = now_s();
    BuiltWorld cached_world = build_world(scenario, options, cached_times);
    ready.push_back(now_s() - t0);
    build.push_back(fresh_times.total() - fresh_times[BuildStage::layers] - fresh_times[BuildStage::hangars]);
    reload.push_back(cached_times.total() - cached_times[BuildStage::layers] - cached_times[BuildStage::hangars]);
    const MeshPlanWorld* cached = cached_world.mesh;

    // Capsule checks: random segments of a fixed length at the layers, over the scene, for about a
    // second per length (5 m: a lattice step; 50 m: a long output segment), through the voxel index
    // and by FCL alone.
    if (r == 0) {
      const Rect area = cached->layers().begin()->second->bounds();
      const SceneTiles& collision = cached->tiles();
      for (auto [way, hits_fn] : {std::pair{"index+fcl", &SceneTiles::capsule_hits}, std::pair{"fcl", &SceneTiles::fcl_capsule_hits}})
        for (double length : {5.0, 50.0}) {
          Rng rng(1);
          std::size_t n = 0, hits = 0;
          const std::uint64_t queries = collision.fcl_queries();
          t0 = now_s();
          while (now_s() - t0 < 1.0)
            for (int k = 0; k < 1000; ++k, ++n) {
              const double z = scenario.layers_m[rng.below(scenario.layers_m.size())];
              const Vec3 a{area.min.x + rng.uniform() * area.width(), area.min.y + rng.uniform() * area.height(), z};
              const double angle = 2 * M_PI * rng.uniform();
              hits += (collision.*hits_fn)(a, {a.x + length * std::cos(angle), a.y + length * std::sin(angle), z}, cached->clearance_m());
            }
          checks.push_back(
              {{"check", way}, {"length_m", length}, {"per_s", n / (now_s() - t0)}, {"hit_share", static_cast<double>(hits) / n},
               {"fcl_queries_per_check", static_cast<double>(collision.fcl_queries() - queries) / n}});
        }
    }
    t0 = now_s();
    const MissionsPlan plan = plan_missions(scenario, *cached, cached_world.mission_ends);
    plan_s.push_back(now_s() - t0);
  }
  nlohmann::ordered_json j = {{"scenario", file},
                              {"repeats", repeats},
                              {"triangles", triangles},
                              {"resolution_m", scenario.mesh()->resolution_m},
                              {"octree_nodes", nodes},
                              {"import_and_voxelize_s_median", median(build)},
                              {"reload_from_cache_s_median", median(reload)},
                              {"world_ready_from_cache_s_median", median(ready)},
                              {"capsule_checks", checks},
                              {"missions", scenario.missions.size()},
                              {"plan_all_missions_s_median", median(plan_s)},
                              {"peak_rss_mb", peak_rss_mb()}};
  out << j.dump(1) << "\n";
  std::filesystem::remove_all(cache);
  return 0;
}

}  // namespace hp
