#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <thread>

#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/memory_budget.h"
#include "hangarplan/planning/fleet_planner.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "hangarplan/planning/pipeline.h"
#include "support/plan_check.h"
#include "support/plan_text.h"

// A fleet over a mesh world, its legs planned and its searches run on several threads against one
// world: the tiles behind check_leg loaded and evicted by the threads at once.

using namespace hp;

namespace {

// A generated 4 x 4 block city (360 m a side), 16 m tiles of 1 m voxels, layers 30 and 60 m over the
// ground; drones with a 300 m range, so that every mission stops at hangars on the way.
Scenario mesh_fleet(const std::string& mesh_file) {
  Scenario s;
  s.file = "mesh-fleet.json";
  s.seed = 5;
  MeshSpec mesh;
  mesh.source.files = {mesh_file};
  mesh.tile_m = 16.0;
  s.world = mesh;
  s.origin = GeoOrigin{};
  s.layers_m = {30, 60};
  s.drone.speed_mps = 5.0;
  s.drone.endurance_s = 60.0;
  s.drone.radius_m = 0.5;
  s.drone.safety_margin_m = 1.0;
  s.hangars.spacing_m = 90.0;
  s.hangars.pads = 2;
  s.fleet.goal_dwell_s = 60.0;
  s.fleet.rules.separation_m = 40.0;
  const double far = 358.0, mid = 180.0;
  const std::vector<std::pair<Vec2, Vec2>> ends{{{2, 2}, {far, far}},   {{far, 2}, {2, far}},   {{2, mid}, {far, mid}}, {{mid, 2}, {mid, far}},
                                                {{far, far}, {2, 2}},   {{2, far}, {far, 2}},   {{far, mid}, {2, mid}}, {{mid, far}, {mid, 2}},
                                                {{2, 2}, {far, mid}},   {{far, 2}, {mid, far}}, {{2, far}, {mid, 2}},   {{far, far}, {2, mid}}};
  for (std::size_t k = 0; k < ends.size(); ++k) {
    MissionSpec m;
    m.id = "m" + std::to_string(k);
    m.path = "missions[" + std::to_string(k) + "]";
    m.start.xy_m = ends[k].first;
    m.start.path = m.path + ".start";
    m.goal.xy_m = ends[k].second;
    m.goal.path = m.path + ".goal";
    m.release_s = 15.0 * static_cast<double>(k);
    s.missions.push_back(m);
  }
  return s;
}

}  // namespace

TEST_CASE("a fleet over a mesh world is the same bytes planned on one thread or four, its tiles shared by the threads", "[fleet][mesh][threads]") {
  CityConfig city;
  city.seed = 3;
  city.blocks = 4;
  const std::string mesh_file = test::temp_path("mesh-fleet.stl");
  REQUIRE(write_binary_stl(generate_city(city), mesh_file));
  const Scenario s = mesh_fleet(mesh_file);
  WorldBuildOptions world_options;
  world_options.tile_memory_bytes = 1;  // one tile resident at a time: the threads evict what the others use
  const BuiltWorld built = build_world(s, world_options, silent_diagnostics());
  const auto& world = dynamic_cast<const MeshPlanWorld&>(*built.world);
  REQUIRE(world.concurrent_queries());
  FleetPlanOptions one, four;
  one.workers = 1;
  four.workers = 4;
  const FleetPlan a = plan_fleet(s, world, built.mission_ends, one);
  const std::size_t evicted = world.tiles().stats().evicted;
  const FleetPlan b = plan_fleet(s, world, built.mission_ends, four);
  CHECK(test::plan_text(a) == test::plan_text(b));
  CHECK(world.tiles().stats().evicted > evicted);
  std::size_t planned = 0, stops = 0;
  for (const MissionResult& m : a.plan.missions) {
    if (!m.outcome.plan) continue;
    ++planned;
    stops += m.outcome.plan->hangar_sequence.size() - 2;
    for (const PlannedLeg& leg : m.outcome.plan->legs) {
      CHECK(leg.within_range);
      CHECK(leg.length_m <= s.drone.range_m());
      CHECK(world.check_leg(leg.waypoints_m).collision_free);
    }
  }
  std::string reasons;
  for (const MissionResult& m : a.plan.missions) reasons += m.outcome.failure + "\n";
  INFO(reasons);
  CHECK(planned >= 10);
  CHECK(stops >= planned);  // relays: the legs are the network's, not one hop each
  std::filesystem::remove(mesh_file);
}

TEST_CASE("a mesh world keeps to its memory budget: what stays whole counted first, a budget below it refused before the build, the tiles in the rest", "[fleet][mesh][memory]") {
  CityConfig city;
  city.seed = 3;
  city.blocks = 4;
  const std::string mesh_file = test::temp_path("mesh-budget.stl"), cache = test::temp_path("mesh-budget-cache");
  std::filesystem::remove_all(cache);
  REQUIRE(write_binary_stl(generate_city(city), mesh_file));
  const Scenario s = mesh_fleet(mesh_file);
  WorldBuildOptions roomy;
  roomy.cache_dir = cache;
  const BuiltWorld cold = build_world(s, roomy, silent_diagnostics());  // fills the cache
  const MeshWorldStats& stats = cold.mesh->stats();
  CHECK(stats.memory_budget_bytes == kDefaultMemoryBytes);
  std::map<std::string, std::uint64_t> part;
  std::uint64_t whole = 0;
  for (const MemoryPart& p : stats.memory) {
    part[p.name.substr(0, p.name.find(" ("))] = p.bytes;
    whole += p.bytes;
  }
  CHECK(part.at("the process itself") == kProcessBytes);
  for (const char* name : {"the triangles", "the ground model", "the layer rasters", "the triangles' lists by tile", "the voxel indexes", "the flight surfaces"}) {
    INFO(name);
    CHECK(part.at(name) > 0);
  }
  CHECK(part.at("the voxel indexes") == cold.mesh->tiles().index_bytes());
  CHECK(part.at("the ground model") == cold.mesh->ground().height_m.size() * 7);

  // Warm, the indexes are counted as cached before anything large is made: a byte less than the
  // parts known then is refused, naming them and a budget that is enough.
  CHECK(cold.mesh->tiles().expected_index_bytes() >= part.at("the voxel indexes"));  // the files hold a little more
  const std::uint64_t before_build = whole - part.at("the voxel indexes") + cold.mesh->tiles().expected_index_bytes();
  WorldBuildOptions tight = roomy;
  tight.max_memory_bytes = before_build - 1;
  std::string message;
  try {
    build_world(s, tight, silent_diagnostics());
  } catch (const InputError& e) {
    message = e.what();
  }
  INFO(message);
  CHECK_THAT(message, Catch::StartsWith("mesh-fleet.json: --max-memory: the budget of "));
  for (const char* name : {"the process itself", "the triangles", "the ground model", "the layer rasters", "the voxel indexes (expected)"}) CHECK_THAT(message, Catch::Contains(name));
  const std::size_t give = message.find("give --max-memory ");
  REQUIRE(give != std::string::npos);
  const double needed_gib = std::stod(message.substr(give + 18));
  CHECK(needed_gib * (1 << 30) >= static_cast<double>(whole));

  // Just enough for the whole parts and the tiles in use: the tiles are evicted to stay within
  // their share while a fleet is planned, and the plan is the one with room to spare.
  const std::uint64_t room = std::max(1u, std::thread::hardware_concurrency()) * cold.mesh->tiles().largest_tile_bytes();
  tight.max_memory_bytes = whole + room + (64 << 10);
  const BuiltWorld warm = build_world(s, tight, silent_diagnostics());
  const SceneTiles& tiles = warm.mesh->tiles();
  CHECK(tiles.max_bytes() == tight.max_memory_bytes - whole + part.at("the voxel indexes") + part.at("the triangles' lists by tile"));
  const FleetPlan fleet = plan_fleet(s, *warm.world, warm.mission_ends);
  CHECK(tiles.stats().evicted > 0);
  CHECK(tiles.stats().peak_held_bytes <= tiles.max_bytes());
  CHECK(test::plan_text(fleet) == test::plan_text(plan_fleet(s, *cold.world, cold.mission_ends)));
  std::filesystem::remove(mesh_file);
  std::filesystem::remove_all(cache);
}
