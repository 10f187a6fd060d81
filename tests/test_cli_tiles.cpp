#include <catch2/catch.hpp>

#include <octomap/OcTree.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/mesh_distance.h"
#include "hangarplan/geometry/octree_collision.h"
#include "hangarplan/geometry/voxelizer.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "hangarplan/planning/pipeline.h"
#include "support/city_data.h"
#include "support/geometry_reference.h"
#include "support/plan_check.h"

using namespace hp;

namespace {

const std::string kCli = HANGARPLAN_CLI;

// The demo's city and scenario in a fresh folder.
std::string demo_scenario(const std::string& name) {
  const std::string dir = test::temp_path(name);
  std::filesystem::remove_all(dir);
  int code = -1;
  test::run_command(kCli + " demo --dir " + dir + " --cache-dir " + dir + "/unused-cache", &code);
  REQUIRE(code == 0);
  return dir;
}

// Beside it, the same scenario with world.tile_m set: its path.
std::string with_tile_m(const std::string& dir, double tile_m) {
  auto scenario = nlohmann::json::parse(test::read_text(dir + "/demo_city.json"));
  scenario["world"]["tile_m"] = tile_m;
  const std::string path = dir + "/demo_city_" + std::to_string(static_cast<int>(tile_m)) + ".json";
  std::ofstream(path) << scenario.dump(1);
  return path;
}

std::map<std::string, std::string> files_in(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out[e.path().filename().string()] = test::read_text(e.path().string());
  return out;
}

std::string plan(const std::string& scenario, const std::string& options, const std::string& output, std::string* log = nullptr) {
  int code = -1;
  const std::string text = test::run_command(kCli + " plan " + scenario + " " + options + " -o " + output, &code);
  INFO(text);
  REQUIRE(code == 0);
  if (log) *log = text;
  return test::read_text(output);
}

}  // namespace

TEST_CASE("tiles list prints tile names only, and tiles build jobs under xargs -P 2 fill the cache a plan fills", "[cli][e2e][mesh][tiles]") {
  const std::string dir = demo_scenario("tiles-jobs");
  const std::string scenario = with_tile_m(dir, 128.0);
  int code = -1;
  const std::string listed = test::run_command("(" + kCli + " tiles list " + scenario + " --cache-dir " + dir + "/jobs 2>/dev/null)", &code);
  REQUIRE(code == 0);
  std::istringstream lines(listed);
  std::size_t tiles = 0;
  for (std::string line; std::getline(lines, line); ++tiles) CHECK(std::regex_match(line, std::regex("x-?[0-9]+y-?[0-9]+")));
  CHECK(tiles == 36);  // 720 m of city, and the streets around it, in 128 m tiles

  // One job per tile, two at a time, into one folder; then the same tiles from one plan process.
  // `tiles list` (above) kept each tile's triangles: the jobs read those and not the source, which is
  // garbage of the same size and time while they run (as make and rsync, they go by size and time).
  const std::string source = dir + "/demo_city.stl";
  const std::string city = test::read_text(source);
  const auto written = std::filesystem::last_write_time(source);
  std::ofstream(source, std::ios::binary) << std::string(city.size(), 'x');
  std::filesystem::last_write_time(source, written);
  std::ofstream(dir + "/tiles.txt") << listed;
  const std::string jobs = test::run_command("xargs -P 2 -I{} " + kCli + " tiles build " + scenario + " --tile {} --cache-dir " + dir + "/jobs < " + dir +
                                                 "/tiles.txt",
                                             &code);
  INFO(jobs);
  std::ofstream(source, std::ios::binary) << city;
  std::filesystem::last_write_time(source, written);
  REQUIRE(code == 0);
  CHECK(std::count(jobs.begin(), jobs.end(), '\n') == static_cast<long>(tiles));
  std::size_t from_own = 0;  // "x0y0: built into ... from its 123 triangles"
  for (std::size_t at = 0; (at = jobs.find(" triangles\n", at)) != std::string::npos; ++at) ++from_own;
  CHECK(from_own == tiles);
  std::string log;
  const std::string planned = plan(scenario, "--cache-dir " + dir + "/one", dir + "/one.json", &log);
  CHECK_THAT(log, Catch::Contains("voxelized"));
  auto from_jobs = files_in(dir + "/jobs");
  auto from_plan = files_in(dir + "/one");
  // An octree, an index and the triangles per tile and their manifest: the list read the sources
  // file by file and kept no whole scene (the plan keeps one, <key>.mesh, and its legs, <key>.legs).
  CHECK(from_jobs.size() == 3 * tiles + 1);
  CHECK(std::erase_if(from_plan, [](const auto& f) { return std::regex_match(f.first, std::regex("[0-9a-f]{16}\\.mesh")); }) == 1);
  CHECK(std::erase_if(from_plan, [](const auto& f) { return std::regex_match(f.first, std::regex("[0-9a-f]{16}\\.legs")); }) == 1);
  std::size_t kept_for_jobs = 0;
  for (auto it = from_jobs.begin(); it != from_jobs.end();)
    if (std::regex_match(it->first, std::regex("[0-9a-f]{16}\\.t128\\.x-?[0-9]+y-?[0-9]+\\.mesh|[0-9a-f]{16}\\.t128\\.tiles"))) {
      ++kept_for_jobs;
      it = from_jobs.erase(it);
    } else {
      ++it;
    }
  CHECK(kept_for_jobs == tiles + 1);
  CHECK(from_jobs == from_plan);
  // A plan over the jobs' cache loads every tile and plans the same bytes.
  CHECK(plan(scenario, "--cache-dir " + dir + "/jobs", dir + "/jobs.json", &log) == planned);
  CHECK_THAT(log, Catch::Contains("loaded from the cache"));
  // A tile again: already there.
  const std::string again = test::run_command(kCli + " tiles build " + scenario + " --tile x0y0 --cache-dir " + dir + "/jobs", &code);
  CHECK(code == 0);
  CHECK_THAT(again, Catch::Contains("x0y0: already in"));
  // A tile whose triangles are lost, and a source changed since the list: the job reads the whole
  // scene (and says so), to the same bytes.
  const auto octree = std::find_if(from_plan.begin(), from_plan.end(), [](const auto& f) { return f.first.ends_with(".bt"); });
  REQUIRE(octree != from_plan.end());
  const std::string tile_file = dir + "/jobs/" + octree->first;
  const std::string stem = tile_file.substr(0, tile_file.size() - 3);
  const std::string tile = stem.substr(stem.rfind('.') + 1);
  // The tile's octree and index built again (they are gone first): what the job says; the octree must
  // come out the same bytes.
  auto rebuild = [&] {
    std::filesystem::remove(stem + ".bt");
    std::filesystem::remove(stem + ".idx");
    int built = -1;
    const std::string log = test::run_command(kCli + " tiles build " + scenario + " --tile " + tile + " --cache-dir " + dir + "/jobs", &built);
    CHECK(built == 0);
    CHECK(test::read_text(tile_file) == octree->second);
    return log;
  };
  // Its triangles changed behind the manifest (a hand edit, another scene's): not used, rebuilt from
  // the whole scene, to the same bytes.
  const std::string mesh_file = stem + ".mesh";
  std::string mesh = test::read_text(mesh_file);
  REQUIRE(mesh.size() > 100);
  mesh[mesh.size() - 20] ^= 0x40;
  std::ofstream(mesh_file, std::ios::binary) << mesh;
  CHECK_THAT(rebuild(), Catch::Contains("not those its manifest lists: reading the whole scene"));
  // The manifest edited by hand, its form kept (the bounds moved): not used, with a warning, and the
  // tile built from the whole scene as it is.
  std::string manifest_file;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/jobs"))
    if (e.path().extension() == ".tiles") manifest_file = e.path().string();
  REQUIRE_FALSE(manifest_file.empty());
  std::string manifest = test::read_text(manifest_file);
  const std::size_t bounds = manifest.find("bounds ");
  REQUIRE(bounds != std::string::npos);
  manifest.insert(bounds + 7, "-");
  std::ofstream(manifest_file, std::ios::binary) << manifest;
  CHECK_THAT(rebuild(), Catch::Contains("the tile manifest is damaged or was edited") && Catch::Contains("reading the whole scene"));
  manifest.erase(bounds + 7, 1);
  std::ofstream(manifest_file, std::ios::binary) << manifest;  // as the list wrote it, for what follows
  for (const char* lost : {".bt", ".idx", ".mesh"}) std::filesystem::remove(stem + lost);
  const std::string whole = test::run_command(kCli + " tiles build " + scenario + " --tile " + tile + " --cache-dir " + dir + "/jobs", &code);
  INFO(whole);
  CHECK(code == 0);
  CHECK_THAT(whole, Catch::Contains("the tile's triangles are missing, damaged or not those its manifest lists: reading the whole scene") && Catch::Contains("from the whole scene"));
  CHECK(test::read_text(tile_file) == octree->second);
  std::filesystem::last_write_time(source, written + std::chrono::seconds(5));
  const std::string changed = test::run_command(kCli + " tiles build " + scenario + " --tile " + tile + " --cache-dir " + dir + "/jobs", &code);
  CHECK(code == 0);
  CHECK_THAT(changed, Catch::Contains("no tile manifest for") && Catch::Contains("already in"));
  // A name that is none, a tile the scene does not have, a grid scenario: usage errors that say why.
  for (auto [arguments, message] : {std::pair<std::string, std::string>{"build " + scenario + " --tile 0_0", "not a tile name"},
                                    {"build " + scenario + " --tile x40y40", "holds no triangle"},
                                    {"list " + std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/paper.json", "world.kind"}}) {
    const std::string log = test::run_command(kCli + " tiles " + arguments + " --cache-dir " + dir + "/jobs", &code);
    INFO(log);
    CHECK(code == 2);
    CHECK_THAT(log, Catch::Contains(message));
  }
  // A cache folder that cannot be made (under a file): the job fails, it does not report a tile built.
  std::ofstream(dir + "/a-file") << "x";
  const std::string unwritable = test::run_command(kCli + " tiles build " + scenario + " --tile x0y0 --cache-dir " + dir + "/a-file/cache", &code);
  INFO(unwritable);
  CHECK(code == 4);
  CHECK_THAT(unwritable, Catch::Contains("could not be written into the cache"));
}

TEST_CASE("tiles list reads the sources a file at a time, and its tiles, with a class left out, are a plan's", "[cli][e2e][mesh][tiles]") {
  const std::string dir = demo_scenario("tiles-files");
  // The demo city in two files, cut at x = 300 m, and a mast beyond it in a third whose class is left
  // out: it widens the model, not the solid, whose bounds cut the tile grid.
  TriangleMesh west, east, mast;
  for (const test::Tri& t : test::read_binary_stl(dir + "/demo_city.stl")) {
    TriangleMesh& half = t[0].x + t[1].x + t[2].x < 900.0 ? west : east;
    const auto v = static_cast<std::uint32_t>(half.vertices.size());
    half.vertices.insert(half.vertices.end(), t.begin(), t.end());
    half.triangles.push_back({v, v + 1, v + 2});
  }
  add_box(mast, {900.0, 350.0}, {2.0, 2.0}, 0.0, 0.0, 260.0);
  for (const auto& [name, mesh] : {std::pair<std::string, const TriangleMesh*>{"west", &west}, {"east", &east}, {"mast", &mast}})
    REQUIRE(write_binary_stl(*mesh, dir + "/" + name + ".stl"));
  auto json = nlohmann::json::parse(test::read_text(dir + "/demo_city.json"));
  json["world"]["sources"] = {"west.stl", "east.stl", "mast.stl"};
  json["world"]["obstacles"] = {"west", "east"};
  json["world"]["tile_m"] = 128.0;
  const std::string scenario = dir + "/three_files.json";
  std::ofstream(scenario) << json.dump(1);

  int code = -1;
  const std::string listed = test::run_command("(" + kCli + " tiles list " + scenario + " --cache-dir " + dir + "/jobs 2>/dev/null)", &code);
  REQUIRE(code == 0);
  const std::string jobs = test::run_command("echo '" + listed + "' | xargs -P 2 -I{} " + kCli + " tiles build " + scenario +
                                                 " --tile {} --cache-dir " + dir + "/jobs",
                                             &code);
  INFO(jobs);
  REQUIRE(code == 0);
  CHECK(jobs.find("whole scene") == std::string::npos);
  plan(scenario, "--cache-dir " + dir + "/one", dir + "/one.json");
  std::set<std::string> names;
  std::istringstream lines(listed);
  for (std::string line; std::getline(lines, line);) names.insert(line);
  std::size_t octrees = 0;
  for (const auto& [file, bytes] : files_in(dir + "/one")) {
    if (!file.ends_with(".bt") && !file.ends_with(".idx")) continue;
    octrees += file.ends_with(".bt");
    CHECK(names.count(file.substr(file.find(".t128.") + 6, file.rfind('.') - file.find(".t128.") - 6)) == 1);
    CHECK(test::read_text(dir + "/jobs/" + file) == bytes);
  }
  CHECK(octrees == names.size());
  CHECK(names.size() == 36);  // as one file: the mast, 260 m tall and 190 m east of the city, is not in it
}

TEST_CASE("a mesh plan is the same bytes whatever the tile size and however few tiles stay in memory", "[cli][e2e][mesh][tiles]") {
  const std::string dir = demo_scenario("tiles-same");
  std::string log;
  const std::string whole = plan(dir + "/demo_city.json", "--cache-dir " + dir + "/a", dir + "/default.json", &log);
  CHECK_THAT(log, Catch::Contains("in 9 tiles of 256 m"));
  CHECK(plan(with_tile_m(dir, 512.0), "--cache-dir " + dir + "/a", dir + "/large.json", &log) == whole);
  CHECK_THAT(log, Catch::Contains("in 4 tiles of 512 m"));
  const std::string small = with_tile_m(dir, 64.0);
  CHECK(plan(small, "--cache-dir " + dir + "/a", dir + "/tiled.json", &log) == whole);
  CHECK_THAT(log, Catch::Contains("in 140 tiles of 64 m") && Catch::Contains("(0 evicted"));
  // About one tile's worth of memory: tiles come and go, from the cache and without one.
  CHECK(plan(small, "--cache-dir " + dir + "/a --tile-memory 0.0005", dir + "/evicted.json", &log) == whole);
  CHECK_THAT(log, Catch::Contains("loaded from the cache") && !Catch::Contains("(0 evicted"));
  CHECK(plan(small, "--cache-dir '' --tile-memory 0.0005", dir + "/rebuilt.json", &log) == whole);
  CHECK_THAT(log, Catch::Contains("voxelized") && !Catch::Contains("(0 evicted"));
}

TEST_CASE("a leg across four tiles is verified by FCL and CGAL tile by tile, as over the whole scene", "[cli][e2e][mesh][tiles]") {
  const Scenario s = load_scenario(with_tile_m(demo_scenario("tiles-leg"), 64.0));
  WorldBuildOptions options;
  options.tile_memory_bytes = 1 << 20;  // a few tiles resident at a time
  const ScenarioPlan result = plan_scenario(s, options, silent_diagnostics(), FleetMode::isolated);
  const auto& world = dynamic_cast<const MeshPlanWorld&>(result.world());
  const TileGrid& grid = world.tiles().grid();

  // The whole scene as one octree and one CGAL tree: the reference the tiles must agree with.
  const TriangleMesh& solid = world.selected().solid;
  const auto tree = build_octree(voxelize(solid, VoxelizeConfig{}));
  tree->toMaxLikelihood();
  tree->prune();
  const OctreeCollision whole(tree, {0.0, 0.0, 0.0});
  const MeshDistance whole_distance(solid);
  const double clearance = world.clearance_m(), lift = world.pad_lift_m();

  std::size_t long_legs = 0;
  for (const MissionResult& m : result.plan.missions) {
    REQUIRE(m.outcome.plan);
    for (const PlannedLeg& leg : m.outcome.plan->legs) {
      std::set<TileId> passed;
      for (std::size_t k = 0; k + 1 < leg.waypoints_m.size(); ++k)
        for (double t = 0.0; t <= 1.0; t += 0.01) {
          const Vec3 p = leg.waypoints_m[k] + t * (leg.waypoints_m[k + 1] - leg.waypoints_m[k]);
          passed.insert(grid.tile_of_voxel(static_cast<long long>(std::floor(p.x)), static_cast<long long>(std::floor(p.y))));
        }
      if (passed.size() < 4) continue;
      ++long_legs;
      INFO("mission " << m.outcome.plan->id << ", a leg over " << passed.size() << " tiles");
      const LegCheck check = world.check_leg(leg.waypoints_m);
      CHECK(check.collision_free);
      std::vector<Vec3> w = leg.waypoints_m;
      w.front().z += lift;
      w.back().z += lift;
      double nearest = 1e9;
      for (std::size_t k = 0; k + 1 < w.size(); ++k) {
        CHECK_FALSE(whole.fcl_capsule_hits(w[k], w[k + 1], clearance));
        nearest = std::min(nearest, whole_distance.segment_distance(w[k], w[k + 1], 100.0));
      }
      CHECK(nearest >= clearance);
      CHECK(check.min_clearance_m == nearest);
    }
  }
  CHECK(long_legs >= 2);

  // Straight through the city at 20 m, over a dozen tiles: the tiles find what the whole scene finds.
  const Rect area = world.layers().begin()->second->bounds();
  const std::vector<Vec3> low{{area.min.x + 5.0, area.min.y + 5.0, 20.0}, {area.max.x - 5.0, area.max.y - 5.0, 20.0}};
  const LegCheck through = world.check_leg(low);
  CHECK_FALSE(through.collision_free);
  CHECK_THAT(through.problem, Catch::Contains("touches the octree"));
  CHECK(whole.fcl_capsule_hits(low[0], low[1], clearance));
  CHECK(world.tiles().stats().evicted > 0);
}

TEST_CASE("demo --size-m generates a city of that size, flown by docked drones beyond 2 km", "[cli][e2e][mesh][tiles]") {
  const std::string dir = test::temp_path("demo-size");
  std::filesystem::remove_all(dir);
  int code = -1;
  const std::string log = test::run_command(kCli + " demo --size-m 2500 --dir " + dir + " --cache-dir " + dir + "/cache", &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK_THAT(log, Catch::Contains("2494 x 2494") && Catch::Contains("in 100 tiles of 256 m"));
  const auto scenario = nlohmann::json::parse(test::read_text(dir + "/demo_city.json"));
  CHECK(scenario.at("drone").at("preset") == "docked");
  CHECK(scenario.at("missions")[0].at("goal").at("xy_m") == nlohmann::json::array({2518.0, 2518.0}));
  const auto planned = nlohmann::json::parse(test::read_text(dir + "/plan.json"));
  CHECK(planned.at("missions").size() == 4);
  CHECK(planned.at("drone").at("range_m") == 36900.0);
  for (const auto& m : planned.at("missions"))
    for (const auto& leg : m.at("legs")) CHECK(leg.at("verified").at("collision_free") == true);
  CHECK(test::run_command(kCli + " demo --size-m 10 --dir " + dir, &code).find("--size-m") != std::string::npos);
  CHECK(code == 2);
}

TEST_CASE("mosaic lays the real NYC tiles over 2 km x 2 km, and its 20 missions plan clear of the real triangles", "[cli][e2e][mesh][city][tiles]") {
  const auto data = test::city_or_skip("nyc_midtown_east");
  if (!data) return;
  const std::string dir = test::temp_path("mosaic");
  std::filesystem::remove_all(dir);
  int code = -1;
  const std::string made = test::run_command(kCli + " mosaic --size-m 2000 --dir " + dir + " --data " + *data + "/..", &code);
  INFO(made);
  REQUIRE(code == 0);
  // Four blocks of Midtown East (55 470 triangles) or Turtle Bay (23 575), and the ground's two.
  const auto buildings = test::read_binary_stl(dir + "/buildings.stl");
  std::size_t midtown = 0;
  for (std::size_t n = buildings.size(), k = 0; k <= 4; ++k)
    if (n == k * 55470 + (4 - k) * 23575) midtown = k + 1;
  CHECK(midtown > 0);
  CHECK(test::read_binary_stl(dir + "/ground.stl").size() == 2);
  const std::string log = test::run_command(kCli + " plan " + dir + "/mosaic.json --cache-dir " + dir + "/cache -o " + dir + "/plan.json", &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK_THAT(log, Catch::Contains("in 64 tiles of 256 m") && Catch::Contains("20 of 20 missions planned"));
  CHECK(log.find("has no data at this point") == std::string::npos);
  const auto plan = nlohmann::json::parse(test::read_text(dir + "/plan.json"));
  REQUIRE(plan.at("missions").size() == 20);
  const double clearance = plan.at("world").at("clearance_m"), lift = clearance + 1.0;
  std::size_t legs = 0;
  for (const auto& m : plan.at("missions"))
    for (const auto& leg : m.at("legs")) {
      ++legs;
      CHECK(leg.at("verified").at("collision_free") == true);
      std::vector<Vec3> w;
      for (const auto& p : leg.at("waypoints_m")) w.push_back({p[0], p[1], p[2]});
      w.front().z += lift;
      w.back().z += lift;
      for (std::size_t k = 0; k + 1 < w.size(); ++k) CHECK(test::segment_mesh_distance(w[k], w[k + 1], buildings, clearance + 1.0) >= clearance - 1e-6);
    }
  CHECK(legs >= 20);
  // The same seed lays the same city.
  const std::string again = test::temp_path("mosaic-again");
  test::run_command(kCli + " mosaic --size-m 2000 --dir " + again + " --data " + *data + "/..", &code);
  CHECK(test::read_text(again + "/buildings.stl") == test::read_text(dir + "/buildings.stl"));
  CHECK(test::read_text(again + "/mosaic.json") == test::read_text(dir + "/mosaic.json"));
  // Released over an hour: the same missions, one every 180 s.
  const std::string hour = test::temp_path("mosaic-hour");
  test::run_command(kCli + " mosaic --size-m 2000 --missions 20 --release-over-s 3600 --dir " + hour + " --data " + *data + "/..", &code);
  REQUIRE(code == 0);
  const auto spread = nlohmann::json::parse(test::read_text(hour + "/mosaic.json")).at("missions");
  const auto at_once = nlohmann::json::parse(test::read_text(dir + "/mosaic.json")).at("missions");
  REQUIRE(spread.size() == 20);
  for (std::size_t k = 0; k < spread.size(); ++k) {
    CHECK(spread[k].at("release_s") == 180.0 * static_cast<double>(k));
    CHECK(spread[k].at("start") == at_once[k].at("start"));
    CHECK_FALSE(at_once[k].contains("release_s"));
  }
  test::run_command(kCli + " mosaic --release-over-s -1 --dir " + hour, &code);
  CHECK(code == 2);
  CHECK_FALSE(nlohmann::json::parse(test::read_text(hour + "/mosaic.json")).contains("fleet"));
  test::run_command(kCli + " mosaic --order soonest --dir " + hour, &code);
  CHECK(code != 0);

  CHECK(nlohmann::json::parse(test::read_text(dir + "/mosaic.json")).at("planner").at("name") == "irrt");

  // A dock network: 12 docks with 3 pads, the missions between them, its legs by the lattice
  // planner, and it plans clean.
  const std::string docks = test::temp_path("mosaic-docks");
  test::run_command(kCli + " mosaic --size-m 2000 --missions 10 --docks 12 --pads 3 --release-over-s 600 --planner lattice --order release --dir " +
                        docks + " --data " + *data + "/..",
                    &code);
  REQUIRE(code == 0);
  const auto network = nlohmann::json::parse(test::read_text(docks + "/mosaic.json"));
  REQUIRE(network.at("hangars").size() == 12);
  std::map<std::string, Vec2> at;
  for (const auto& h : network.at("hangars")) {
    CHECK(h.at("pads") == 3);
    at[h.at("id")] = {h.at("x_m"), h.at("y_m")};
  }
  CHECK(at.count("D1") == 1);
  CHECK(network.at("fleet").at("goal_dwell_s") == 600.0);
  CHECK(network.at("fleet").at("order") == "release");
  CHECK(network.at("charging").at("min_stop_s") == 60.0);
  for (const auto& m : network.at("missions")) {
    const std::string from = m.at("start").at("hangar"), to = m.at("goal").at("hangar");
    CHECK(distance(at.at(from), at.at(to)) >= 1000.0);
  }
  const std::string planned = test::run_command(kCli + " plan " + docks + "/mosaic.json --cache-dir " + dir + "/cache -o " + docks + "/plan.json", &code);
  INFO(planned);
  CHECK(code == 0);
  CHECK_THAT(planned, Catch::Contains("10 of 10 missions planned"));
  CHECK(network.at("planner").at("name") == "lattice");
  // Flown by the lattice planner, or by the exact one where it found a shorter way than a lattice
  // path more than 2 % over the straight line: never by IRRT.
  int dock_legs = 0;
  const auto dock_plan = nlohmann::json::parse(test::read_text(docks + "/plan.json"));
  for (const auto& m : dock_plan.at("missions"))
    for (const auto& leg : m.at("legs")) {
      const std::string by = leg.at("planner");
      CHECK((by == "lattice" || by == "optimal"));
      ++dock_legs;
    }
  CHECK(dock_legs >= 10);
  for (const char* bad : {"--docks 1", "--docks -3", "--pads 0", "--goal-dwell-s -1", "--min-stop-s -1", "--planner nope"}) {
    test::run_command(kCli + " mosaic " + bad + " --dir " + docks + "-bad", &code);
    CHECK(code == 2);
  }
}
