#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <octomap/OcTree.h>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "hangarplan/planning/pipeline.h"
#include "support/geometry_reference.h"
#include "support/city_data.h"
#include "support/mesh_files.h"
#include "support/plan_check.h"

using namespace hp;

namespace {

const std::string kCli = HANGARPLAN_CLI;
const std::string kSource = HANGARPLAN_SOURCE_DIR;

// The mesh world of a scenario, built as `plan` builds it.
std::unique_ptr<MeshPlanWorld> mesh_world(const Scenario& s, const std::string& cache_dir = "") {
  WorldBuildOptions options;
  options.cache_dir = cache_dir;
  BuiltWorld built = build_world(s, options, silent_diagnostics());
  return std::unique_ptr<MeshPlanWorld>(dynamic_cast<MeshPlanWorld*>(built.world.release()));
}

// Every leg of a mesh plan.json, re-checked by the test alone: on its hangars, within range, flagged
// verified, and (pads lifted by the clearance and a voxel, as the planner's own check) at least the
// clearance away from every triangle, by brute force over the original triangles.
void recheck_mesh_plan(const nlohmann::json& plan, const std::vector<test::Tri>& triangles) {
  const double clearance = plan.at("world").at("clearance_m");
  const double lift = clearance + plan.at("world").at("resolution_m").get<double>();
  const double range = plan.at("drone").at("range_m");
  std::map<std::string, nlohmann::json> hangars;
  for (const auto& h : plan.at("hangars")) hangars[h.at("id")] = h;
  REQUIRE_FALSE(plan.at("missions").empty());
  for (const auto& m : plan.at("missions"))
    for (const auto& leg : m.at("legs")) {
      INFO("mission " << m.at("id") << " leg " << leg.at("from") << "->" << leg.at("to"));
      CHECK(leg.at("verified").at("collision_free") == true);
      CHECK(leg.at("length_m").get<double>() <= range);
      std::vector<Vec3> w;
      for (const auto& p : leg.at("waypoints_m")) w.push_back({p[0], p[1], p[2]});
      const auto& from = hangars.at(leg.at("from"));
      const auto& to = hangars.at(leg.at("to"));
      CHECK(w.front() == Vec3{from.at("x_m"), from.at("y_m"), from.at("z_m")});
      CHECK(w.back() == Vec3{to.at("x_m"), to.at("y_m"), to.at("z_m")});
      w.front().z += lift;
      w.back().z += lift;
      for (std::size_t k = 0; k + 1 < w.size(); ++k) {
        INFO("segment " << k);
        CHECK(test::segment_mesh_distance(w[k], w[k + 1], triangles, clearance + 1.0) >= clearance - 1e-6);
      }
    }
}

}  // namespace

TEST_CASE("hangarplan demo plans the generated city, and every leg clears the triangles", "[cli][e2e][mesh]") {
  const std::string dir = test::temp_path("demo");
  const std::string cache = test::temp_path("demo-cache");
  int code = -1;
  const std::string log = test::run_command(kCli + " demo --dir " + dir + " --cache-dir " + cache, &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK_THAT(log, Catch::Contains("voxelized"));
  const auto plan = nlohmann::json::parse(test::read_text(dir + "/plan.json"));
  CHECK(plan.at("world").at("kind") == "mesh");
  CHECK(plan.at("missions").size() == 4);
  std::size_t stops = 0;
  for (const auto& m : plan.at("missions")) stops += m.at("schedule").at("stops").size();
  CHECK(stops > 0);  // the city-tile drone needs hangar stops
  recheck_mesh_plan(plan, test::read_binary_stl(dir + "/demo_city.stl"));

  // The second run loads the voxels from the cache and plans the same routes.
  const std::string again = test::run_command(kCli + " plan " + dir + "/demo_city.json --cache-dir " + cache + " -o " + dir + "/again.json", &code);
  CHECK(code == 0);
  CHECK_THAT(again, Catch::Contains("loaded from the cache"));
  CHECK(nlohmann::json::parse(test::read_text(dir + "/again.json")).at("missions") == plan.at("missions"));
  // Without the restart onto a huge-page heap: the heap's layout does not change the plan.
  const std::string small = test::run_command("HANGARPLAN_SMALL_PAGES=1 " + kCli + " plan " + dir + "/demo_city.json --cache-dir " + cache +
                                                  " -o " + dir + "/small.json",
                                              &code);
  CHECK(code == 0);
  CHECK(test::read_text(dir + "/small.json") == test::read_text(dir + "/again.json"));
}

TEST_CASE("the voxel cache reloads the same octree of every tile", "[mesh][cache]") {
  const std::string dir = test::temp_path("cache-demo");
  int code = -1;
  test::run_command(kCli + " demo --dir " + dir + " --cache-dir " + test::temp_path("unused-cache"), &code);
  REQUIRE(code == 0);
  const Scenario s = load_scenario(dir + "/demo_city.json");
  const std::string cache = test::temp_path("cache-reload");
  std::filesystem::remove_all(cache);
  const auto built = mesh_world(s, cache);
  const auto loaded = mesh_world(s, cache);
  CHECK_FALSE(built->stats().from_cache);
  CHECK(loaded->stats().from_cache);
  auto trees = [](const MeshPlanWorld& world) {
    std::vector<std::string> out;
    world.tiles().for_each_octree([&](const octomap::OcTree& tree, Vec3) {
      std::ostringstream bytes;
      tree.writeBinaryConst(bytes);
      out.push_back(bytes.str());
    });
    return out;
  };
  CHECK(built->stats().tiles > 1);
  CHECK(trees(*built) == trees(*loaded));
  // Each entry is an OctoMap .bt file that OctoMap's own reader takes.
  const TileId first = built->tiles().tiles().front();
  octomap::OcTree reread(0.1);
  CHECK(reread.readBinary(built->tiles().tile_file(first)));
  std::size_t nodes = 0;
  built->tiles().for_each_octree([&](const octomap::OcTree& tree, Vec3) { nodes = nodes ? nodes : tree.size(); });
  CHECK(reread.size() == nodes);
  // A different resolution is a different cache entry.
  Scenario coarse = s;
  std::get<MeshSpec>(coarse.world).resolution_m = 2.0;
  CHECK_FALSE(mesh_world(coarse, cache)->stats().from_cache);
}

TEST_CASE("a plan over NYC Midtown East clears the real triangles on every leg", "[cli][e2e][mesh][city]") {
  const auto folder = test::city_or_skip("nyc_midtown_east");
  if (!folder) return;
  const std::string data = *folder;
  REQUIRE(std::filesystem::exists(data + "/surroundings.stl"));
  const std::string path = test::nyc_midtown_east_scenario(data);
  const std::string out = test::temp_path("nyc-plan.json");
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + path + " -o " + out + " --cache-dir " + test::temp_path("nyc-cache"), &code);
  INFO(log);
  REQUIRE(code == 0);
  std::vector<test::Tri> triangles;
  for (const char* f : {"/surroundings.stl", "/citicorp_tower.stl", "/citicorp_stilts.stl"}) {
    const auto part = test::read_binary_stl(data + f);
    triangles.insert(triangles.end(), part.begin(), part.end());
  }
  CHECK(triangles.size() == 55470);
  const auto plan = nlohmann::json::parse(test::read_text(out));
  recheck_mesh_plan(plan, triangles);
  // Obstacles at every layer: the layers differ, and some leg bends (is not a straight line).
  bool bends = false;
  for (const auto& m : plan.at("missions"))
    for (const auto& leg : m.at("legs")) bends = bends || leg.at("waypoints_m").size() > 4;
  CHECK(bends);
}

TEST_CASE("ten drones over NYC Midtown East: all planned as a fleet, check clean, every leg clear of the triangles",
          "[cli][e2e][mesh][city][fleet]") {
  const auto folder = test::city_or_skip("nyc_midtown_east");
  if (!folder) return;
  const std::string data = *folder;
  const std::string path = test::nyc_midtown_east_scenario(data, "nyc_midtown_east_fleet.json");
  const std::string out = test::temp_path("nyc-fleet-plan.json");
  int code = -1;
  std::string log = test::run_command(kCli + " plan " + path + " -o " + out + " --cache-dir " + test::temp_path("nyc-cache"), &code);
  INFO(log);
  REQUIRE(code == 0);
  const auto plan = nlohmann::json::parse(test::read_text(out));
  CHECK(plan.at("missions").size() == 10);
  CHECK(plan.at("unplanned").empty());
  CHECK(plan.at("fleet").at("violations") == 0);
  std::vector<test::Tri> triangles;
  for (const char* f : {"/surroundings.stl", "/citicorp_tower.stl", "/citicorp_stilts.stl"}) {
    const auto part = test::read_binary_stl(data + f);
    triangles.insert(triangles.end(), part.begin(), part.end());
  }
  recheck_mesh_plan(plan, triangles);
  log = test::run_command(kCli + " check " + out, &code);
  CHECK(code == 0);
  CHECK_THAT(log, Catch::Contains("0 violations"));
  // Planned each alone, the same missions conflict.
  const std::string isolated = test::temp_path("nyc-fleet-isolated.json");
  test::run_command(kCli + " plan " + path + " --isolated -o " + isolated + " --cache-dir " + test::temp_path("nyc-cache"), &code);
  REQUIRE(code == 0);
  CHECK(nlohmann::json::parse(test::read_text(isolated)).at("fleet").at("violations").get<int>() > 0);
}

TEST_CASE("validate reports the grid abstraction against the real city", "[cli][e2e][mesh][validate]") {
  const std::string dir = test::temp_path("validate-demo");
  int code = -1;
  test::run_command(kCli + " demo --dir " + dir + " --cache-dir " + test::temp_path("validate-cache"), &code);
  REQUIRE(code == 0);
  const std::string report = test::temp_path("validation.json");
  const std::string log = test::run_command(kCli + " validate " + dir + "/demo_city.json --cell-m 30 --json " + report + " --cache-dir " +
                                                test::temp_path("validate-cache"),
                                            &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK_THAT(log, Catch::Contains("Cell agreement per layer") && Catch::Contains("grid legs collide"));
  const auto r = nlohmann::json::parse(test::read_text(report));
  CHECK(r.at("format") == "hangarplan.validation/1");
  REQUIRE(r.at("layers").size() == 4);
  for (const auto& l : r.at("layers")) {
    CHECK(l.at("agree").get<int>() + l.at("grid_free_but_geometry").get<int>() + l.at("grid_blocked_but_free").get<int>() == l.at("cells").get<int>());
    // Heights round up to the next layer, so the grid never misses geometry outside the hangar cells.
    CHECK(l.at("grid_free_but_geometry").get<int>() <= r.at("grid").at("hangar_cells_cleared").get<int>());
  }
  CHECK(r.at("grid").at("cell_m") == 30.0);
  CHECK(r.at("missions").size() == 4);
  // A grid world is refused.
  test::run_command(kCli + " validate " + kSource + "/data/scenarios/paper.json", &code);
  CHECK(code == 2);
}

TEST_CASE("listed mesh hangars stand on the roof or the ground under them", "[mesh][hangars]") {
  // Two 40 m towers with a flat 12 m block between them; one hangar on the block's roof, one on the
  // ground on each side.
  TriangleMesh city;
  add_box(city, {0, 0}, {20, 20}, 0.0, 0.0, 12.0);
  add_box(city, {0, 60}, {10, 10}, 0.0, 0.0, 40.0);
  const std::string mesh = test::temp_path("roof.stl");
  REQUIRE(write_binary_stl(city, mesh));
  nlohmann::json doc = {
      {"format", "hangarplan.scenario/1"},
      {"world", {{"kind", "mesh"}, {"sources", {mesh}}, {"resolution_m", 1.0}, {"lattice_m", 5.0}}},
      {"drone", {{"preset", "city-tile"}, {"radius_m", 0.5}, {"safety_margin_m", 1.0}}},
      {"hangars", {{{"id", "roof"}, {"x_m", 0.0}, {"y_m", 0.0}}, {{"id", "west"}, {"x_m", -60.0}, {"y_m", 0.0}},
                   {{"id", "north"}, {"x_m", 0.0}, {"y_m", 120.0}}}},
      {"missions", {{{"id", "a"}, {"start", {{"hangar", "west"}}}, {"goal", {{"hangar", "north"}}}, {"layer_m", 30}}}}};
  const std::string path = test::temp_path("roof.json");
  std::ofstream(path) << doc.dump();
  const Scenario s = load_scenario(path);
  const auto world = mesh_world(s);
  REQUIRE(world->hangars().size() == 3);
  CHECK(world->hangars()[0].position_m.z == Approx(12.0).margin(1e-6));
  CHECK(world->hangars()[1].position_m.z == 0.0);
  // A hangar inside the tower's footprint has no free climb: a clear error naming the hangar.
  doc["hangars"][1]["x_m"] = 0.0;
  doc["hangars"][1]["y_m"] = 60.0;
  doc["hangars"][1]["z_m"] = 20.0;
  std::ofstream(path) << doc.dump();
  const Scenario bad = load_scenario(path);
  CHECK_THROWS_WITH(mesh_world(bad), Catch::Contains("hangars[1]") && Catch::Contains("no free climb"));
  // Cells are grid-only.
  doc["hangars"][1] = {{"id", "west"}, {"cell", {1, 1}}};
  std::ofstream(path) << doc.dump();
  CHECK_THROWS_WITH(load_scenario(path), Catch::Contains("hangars[1].cell") && Catch::Contains("grid worlds"));
}

TEST_CASE("a city lying on its side gets a warning that names world.up", "[cli][mesh][errors]") {
  // A street of towers as a Y-up file would put it when read as Z-up: 300 m tall, 40 m deep.
  TriangleMesh side;
  for (int k = 0; k < 5; ++k) add_box(side, {60.0 * k, 0.0}, {20.0, 20.0}, 0.0, 0.0, 300.0 - 40.0 * k);
  const std::string stl = test::temp_path("side.stl");
  REQUIRE(write_binary_stl(side, stl));
  const nlohmann::json scenario = {{"format", "hangarplan.scenario/1"},
                                   {"world", {{"kind", "mesh"}, {"sources", {stl}}, {"resolution_m", 2.0}, {"lattice_m", 10.0}}},
                                   {"drone", {{"preset", "city-tile"}, {"radius_m", 0.5}}},
                                   {"hangars", {{"spacing_m", 100.0}}},
                                   {"missions", {{{"id", "m"}, {"start", {{"xy_m", {-60.0, -60.0}}}}, {"goal", {{"xy_m", {300.0, 60.0}}}}}}}};
  const std::string path = test::temp_path("side.json");
  std::ofstream(path) << scenario.dump();
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + path + " --cache-dir " + test::temp_path("side-cache"), &code);
  CHECK_THAT(log, Catch::Contains("warning") && Catch::Contains("check world.up") && Catch::Contains("300 m"));
}

namespace {

// PROJ's own command line tool: (lat, lon) of a point in a CRS.
std::pair<double, double> cs2cs_lat_lon(const std::string& crs, double x, double y) {
  int code = -1;
  char command[256];
  std::snprintf(command, sizeof command, "echo '%.4f %.4f 0' | cs2cs -f %%.10f %s EPSG:4326", x, y, crs.c_str());
  const std::string out = test::run_command(command, &code);
  REQUIRE(code == 0);
  std::istringstream in(out);
  double lat = 0.0, lon = 0.0;
  in >> lat >> lon;
  return {lat, lon};
}

// The distance from a local point to the nearest vertex of the mesh.
double nearest_vertex_m(const TriangleMesh& mesh, Vec3 p) {
  double best = 1e300;
  for (const Vec3& v : mesh.vertices) best = std::min(best, distance(v, p));
  return best;
}

Vec3 local_of(const GeoOrigin& origin, double lat, double lon, double alt_m) {
  return Georef(origin).to_local({lat, lon, alt_m});
}

// A 12 m x 8 m block, 20 m tall, in the Delft centre (its south-west corner east_m of it), its
// vertices in EPSG:7415 through a transform: a CityJSON file, its path.
std::string delft_block(const std::string& name, double east_m) {
  const nlohmann::json model = {
      {"type", "CityJSON"}, {"version", "2.0"},
      {"transform", {{"scale", {0.001, 0.001, 0.001}}, {"translate", {84880.0 + east_m, 447590.0, 0.0}}}},
      {"metadata", {{"referenceSystem", "https://www.opengis.net/def/crs/EPSG/0/7415"}}},
      {"CityObjects", {{"b", {{"type", "Building"},
                              {"geometry", {{{"type", "Solid"}, {"lod", "1"},
                                             {"boundaries", nlohmann::json::parse("[[[[0,3,2,1]],[[4,5,6,7]],[[0,1,5,4]],[[1,2,6,5]],[[2,3,7,6]],[[3,0,4,7]]]]")}}}}}}}},
      {"vertices", {{0, 0, 0}, {12000, 0, 0}, {12000, 8000, 0}, {0, 8000, 0}, {0, 0, 20000}, {12000, 0, 20000}, {12000, 8000, 20000}, {0, 8000, 20000}}}};
  const std::string file = test::temp_path(name);
  std::ofstream(file) << model.dump();
  return file;
}

}  // namespace

TEST_CASE("a CityJSON model in RD New + NAP lands where PROJ's cs2cs puts its vertices", "[cli][mesh][crs]") {
  const std::string file = delft_block("block.city.json", 0.0);
  MeshImportConfig config;
  config.sources = {file};
  const ImportedMesh m = import_meshes(config);  // the CRS as the file declares it
  CHECK(m.report.crs == "EPSG:7415");
  REQUIRE(m.report.origin);
  for (const auto& [dx, dy] : {std::pair{0.0, 0.0}, {12.0, 0.0}, {12.0, 8.0}, {0.0, 8.0}}) {
    const auto [lat, lon] = cs2cs_lat_lon("EPSG:7415", 84880.0 + dx, 447590.0 + dy);
    CHECK(nearest_vertex_m(m.mesh, local_of(*m.report.origin, lat, lon, 20.0)) < 0.01);
  }
  // The same block given with an origin of the scenario's and the CRS named there.
  config.crs = "EPSG:7415";
  config.origin = GeoOrigin{52.0, 4.36, 0.0};
  const ImportedMesh given = import_meshes(config);
  const auto [lat, lon] = cs2cs_lat_lon("EPSG:7415", 84880.0, 447590.0);
  CHECK(nearest_vertex_m(given.mesh, local_of(*config.origin, lat, lon, 0.0)) < 0.01);
  // A CRS PROJ does not know is named.
  config.crs = "EPSG:999999";
  CHECK_THROWS_WITH(import_meshes(config), Catch::Contains("world.crs") && Catch::Contains("EPSG:999999"));
}

TEST_CASE("the import file by file gives import_meshes' triangles, placed by the CRS a later file declares, at the middle of them all",
          "[cli][mesh][crs][tiles]") {
  // An STL in RD New coordinates that declares nothing, then two CityJSON blocks that declare EPSG:7415.
  TriangleMesh plinth;
  add_box(plinth, {84860.0, 447580.0}, {4.0, 4.0}, 0.0, 0.0, 3.0);
  const std::string stl = test::temp_path("plinth.stl");
  REQUIRE(write_binary_stl(plinth, stl));
  MeshImportConfig config;
  config.sources = {stl, delft_block("block-a.city.json", 0.0), delft_block("block-b.city.json", 300.0)};
  for (const bool given : {false, true}) {
    if (given) {
      config.crs = "EPSG:7415";
      config.origin = GeoOrigin{52.0, 4.36, 0.0};
    }
    const ImportedMesh whole = import_meshes(config);
    REQUIRE(whole.report.crs == "EPSG:7415");
    TriangleMesh by_file;
    std::size_t files = 0;
    const ImportReport report = import_meshes_by_file(config, silent_diagnostics(), [&](TriangleMesh& mesh, const ImportedFile& file) {
      CHECK(file.path == config.sources[files++]);
      by_file.append(mesh);
    });
    CHECK(files == 3);
    CHECK(by_file.vertices == whole.mesh.vertices);  // to the last bit
    CHECK(by_file.triangles == whole.mesh.triangles);
    CHECK(report.crs == whole.report.crs);
    REQUIRE(report.origin);
    CHECK(report.origin->lat == whole.report.origin->lat);
    CHECK(report.origin->lon == whole.report.origin->lon);
    CHECK(report.triangles == whole.report.triangles);
    CHECK(report.bounds.min == whole.report.bounds.min);
    CHECK(report.bounds.max == whole.report.bounds.max);
  }
}

TEST_CASE("the committed Delft scenario: CityJSON in its CRS, vertices where cs2cs puts them, missions in WGS 84, all planned",
          "[cli][mesh][crs][city]") {
  const auto delft = test::city_or_skip("delft");
  if (!delft) return;
  auto scenario = nlohmann::json::parse(test::read_text(std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/delft_cityjson.json"));
  scenario["world"]["sources"] = {*delft + "/delft.city.json"};
  const std::string path = test::temp_path("delft_cityjson.json");
  std::ofstream(path) << scenario.dump();
  const std::string out = test::temp_path("delft-cityjson-plan.json");
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + path + " -o " + out + " --cache-dir " + test::temp_path("delft-cache"), &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK(log.find("world.origin") == std::string::npos);  // placed by its CRS: no warning about a missing origin
  const auto plan = nlohmann::json::parse(test::read_text(out));
  CHECK(plan.at("unplanned").empty());
  CHECK(plan.at("fleet").at("violations") == 0);
  CHECK(plan.at("world").at("crs") == "EPSG:7415");
  const auto& o = plan.at("world").at("origin");
  const GeoOrigin origin{o.at("lat"), o.at("lon"), o.at("alt_m")};
  CHECK(origin.lat == Approx(52.0122).margin(0.001));  // PROVENANCE: the area's centre, 52.0122 N, 4.3658 E
  CHECK(origin.lon == Approx(4.3658).margin(0.001));
  // Each mission starts on a hangar within a metre of where its [lon, lat] is.
  std::map<std::string, nlohmann::json> hangars;
  for (const auto& h : plan.at("hangars")) hangars[h.at("id")] = h;
  for (std::size_t k = 0; k < plan.at("missions").size(); ++k) {
    const auto& given = scenario.at("missions")[k].at("start").at("lonlat");
    const Vec3 expected = Georef(origin).to_local({given[1].get<double>(), given[0].get<double>(), 0.0});
    const auto& h = hangars.at(plan.at("missions")[k].at("start"));
    CHECK(std::hypot(h.at("x_m").get<double>() - expected.x, h.at("y_m").get<double>() - expected.y) < 1.0);
  }
  // The model in the plan's frame: some vertices of the file, through its transform, against cs2cs.
  MeshImportConfig config;
  config.sources = {*delft + "/delft.city.json"};
  config.crs = "EPSG:7415";
  config.origin = origin;
  const ImportedMesh m = import_meshes(config);
  const auto doc = nlohmann::json::parse(test::read_text(*delft + "/delft.city.json"));
  const auto& t = doc.at("transform");
  for (std::size_t k : {std::size_t{0}, std::size_t{5000}, std::size_t{18000}}) {
    const auto& v = doc.at("vertices")[k];
    double p[3];
    for (int i = 0; i < 3; ++i) p[i] = v[i].get<double>() * t.at("scale")[i].get<double>() + t.at("translate")[i].get<double>();
    const auto [lat, lon] = cs2cs_lat_lon("EPSG:7415", p[0], p[1]);
    CHECK(nearest_vertex_m(m.mesh, local_of(origin, lat, lon, p[2])) < 2.0);
  }
  std::vector<test::Tri> tris;
  for (std::size_t k = 0; k < m.mesh.triangles.size(); ++k) tris.push_back(m.mesh.triangle(k));
  recheck_mesh_plan(plan, tris);
}

namespace {

// A hand-made terrain: a 40 m hill on a 300 m x 120 m grid of 5 m squares, each cut into two
// triangles as below; its height anywhere by the same triangles (the reference the test holds).
struct HillTerrain {
  static constexpr double kStep = 5.0;
  static constexpr int kNx = 60, kNy = 24;
  static double node(int i, int j) {
    const double x = i * kStep - 150.0, y = j * kStep - 60.0;
    return 40.0 * std::exp(-(x * x + y * y) / (2 * 30.0 * 30.0));
  }
  static double height(Vec2 p) {
    const double fx = (p.x + 150.0) / kStep, fy = (p.y + 60.0) / kStep;
    const int i = std::clamp(static_cast<int>(fx), 0, kNx - 1), j = std::clamp(static_cast<int>(fy), 0, kNy - 1);
    const double u = fx - i, v = fy - j;
    // Triangles (i,j)-(i+1,j)-(i+1,j+1) below the diagonal, (i,j)-(i+1,j+1)-(i,j+1) above it.
    if (u >= v) return node(i, j) + u * (node(i + 1, j) - node(i, j)) + v * (node(i + 1, j + 1) - node(i + 1, j));
    return node(i, j) + v * (node(i, j + 1) - node(i, j)) + u * (node(i + 1, j + 1) - node(i, j + 1));
  }
  static TriangleMesh mesh() {
    TriangleMesh m;
    for (int j = 0; j <= kNy; ++j)
      for (int i = 0; i <= kNx; ++i) m.vertices.push_back({i * kStep - 150.0, j * kStep - 60.0, node(i, j)});
    const std::uint16_t terrain = m.class_index("Terrain");
    auto id = [](int i, int j) { return static_cast<std::uint32_t>(j * (kNx + 1) + i); };
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) {
        m.add_triangle({id(i, j), id(i + 1, j), id(i + 1, j + 1)}, terrain);
        m.add_triangle({id(i, j), id(i + 1, j + 1), id(i, j + 1)}, terrain);
      }
    return m;
  }
};

}  // namespace

// The hill (and what stands on it) as a mesh scenario: hangars W and E, one mission W -> E at 30 m,
// planned; the plan.
nlohmann::json plan_over_hill(const TriangleMesh& city, const std::string& name, Vec2 w, Vec2 e, const std::string& expect_in_log = "") {
  const std::string obj = test::write_mesh(city, name, "obj");
  const nlohmann::json scenario = {
      {"format", "hangarplan.scenario/1"},
      {"world", {{"kind", "mesh"}, {"sources", {obj}}, {"resolution_m", 1.0}, {"lattice_m", 5.0}, {"origin", {{"lat", 47.0}, {"lon", 8.0}}}}},
      {"drone", {{"preset", "city-tile"}, {"radius_m", 0.5}}},
      {"hangars", {{{"id", "W"}, {"x_m", w.x}, {"y_m", w.y}}, {{"id", "E"}, {"x_m", e.x}, {"y_m", e.y}}}},
      {"missions", {{{"id", "over"}, {"start", {{"hangar", "W"}}}, {"goal", {{"hangar", "E"}}}, {"layer_m", 30}}}}};
  const std::string path = test::temp_path(name + ".json");
  std::ofstream(path) << scenario.dump();
  const std::string out = test::temp_path(name + "-plan.json");
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + path + " -o " + out + " --cache-dir " + test::temp_path(name + "-cache"), &code);
  INFO(log);
  REQUIRE(code == 0);
  if (!expect_in_log.empty()) CHECK_THAT(log, Catch::Contains(expect_in_log));
  return nlohmann::json::parse(test::read_text(out));
}

TEST_CASE("layers above the ground: a 30 m route over a hill stays 30 m above it, FCL and the triangles agree", "[cli][mesh][ground]") {
  TriangleMesh city = HillTerrain::mesh();
  // A tower beside the hill's top, 50 m above the ground there: at the 30 m layer it is in the way.
  test::add_classed_box(city, {0, 12}, {6, 6}, HillTerrain::height({0, 12}) + 50.0, "Building");
  const auto plan = plan_over_hill(city, "hill", {-140.0, 8.0}, {140.0, 14.0}, "ground: 2880 triangles of ground classes");
  CHECK(plan.at("world").at("layers_reference") == "ground");
  std::vector<test::Tri> tris;
  for (std::size_t k = 0; k < city.triangles.size(); ++k) tris.push_back(city.triangle(k));
  recheck_mesh_plan(plan, tris);
  // The pads stand on the terrain; the cruise (between take-off and landing) keeps 30 m above the
  // ground under it, within the ground model's columns (1 m: the slope over half a column), and
  // climbs over the hill: its highest point is over 30 m above the lowest pad.
  for (const auto& h : plan.at("hangars")) CHECK(h.at("z_m").get<double>() == Approx(HillTerrain::height({h.at("x_m"), h.at("y_m")})).margin(0.05));
  const auto& w = plan.at("missions")[0].at("legs")[0].at("waypoints_m");
  REQUIRE(w.size() > 4);
  double lowest = 1e9, highest = -1e9;
  for (std::size_t k = 1; k + 2 < w.size(); ++k) {
    const Vec3 a{w[k][0], w[k][1], w[k][2]}, b{w[k + 1][0], w[k + 1][1], w[k + 1][2]};
    for (int i = 0; i <= 100; ++i) {
      const Vec3 p = a + (i / 100.0) * (b - a);
      lowest = std::min(lowest, p.z - HillTerrain::height({p.x, p.y}));
      highest = std::max(highest, p.z);
    }
  }
  CHECK(lowest >= 30.0 - 0.5);
  CHECK(highest > 30.0 + 30.0);
  // The tower stands in the straight line's way at 30 m: the route goes round it.
  bool bends = false;
  for (std::size_t k = 1; k + 1 < w.size(); ++k) bends = bends || std::fabs(w[k][1].get<double>() - 8.0 - (w[k][0].get<double>() + 140.0) * 6.0 / 280.0) > 3.0;
  CHECK(bends);
}

TEST_CASE("IRRT flies round a wide building on the hill's flank, where it used to leave the leg to the exact planner", "[cli][mesh][ground][irrt]") {
  // A block 70 m across the route on the flank, 45 m above the ground there: at the 30 m layer the way
  // round leaves the start-goal box padded by two lattice steps (10 m). IRRT used to fill that box and
  // stall, and the exact planner flew the leg; it widens its box now and flies it itself.
  TriangleMesh city = HillTerrain::mesh();
  test::add_classed_box(city, {60, 10}, {8, 35}, HillTerrain::height({60, 10}) + 45.0, "Building");
  const auto plan = plan_over_hill(city, "flank", {-140.0, 10.0}, {140.0, 10.0});
  const auto& leg = plan.at("missions")[0].at("legs")[0];
  CHECK(leg.at("planner") == "irrt");
  std::vector<test::Tri> tris;
  for (std::size_t k = 0; k < city.triangles.size(); ++k) tris.push_back(city.triangle(k));
  recheck_mesh_plan(plan, tris);
  // Round the block's end, not through it.
  double furthest = 0.0;
  for (const auto& w : leg.at("waypoints_m")) furthest = std::max(furthest, std::fabs(w[1].get<double>() - 10.0));
  CHECK(furthest > 25.0);
}

TEST_CASE("the committed Den Haag scenario: its terrain as ground, every leg clear of the triangles, check clean", "[cli][mesh][city][ground]") {
  const auto folder = test::city_or_skip("den_haag");
  if (!folder) return;
  auto scenario = nlohmann::json::parse(test::read_text(std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/den_haag_cityjson.json"));
  scenario["world"]["sources"] = {*folder + "/DenHaag_01.city.json.zip"};
  const std::string path = test::temp_path("den_haag_cityjson.json");
  std::ofstream(path) << scenario.dump();
  const std::string out = test::temp_path("den-haag-plan.json");
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + path + " -o " + out + " --cache-dir " + test::temp_path("den-haag-cache"), &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK_THAT(log, Catch::Contains("ground: 5595 triangles of ground classes"));  // PROVENANCE: 5 595 terrain triangles
  CHECK(log.find("warning") == std::string::npos);
  const auto plan = nlohmann::json::parse(test::read_text(out));
  CHECK(plan.at("unplanned").empty());
  CHECK(plan.at("fleet").at("violations") == 0);
  // The pads on the dunes: not at one height.
  double low = 1e9, high = -1e9;
  for (const auto& h : plan.at("hangars")) {
    low = std::min(low, h.at("z_m").get<double>());
    high = std::max(high, h.at("z_m").get<double>());
  }
  CHECK(high - low > 3.0);
  MeshImportConfig config;
  config.sources = {*folder + "/DenHaag_01.city.json.zip"};
  const auto& o = plan.at("world").at("origin");
  config.origin = GeoOrigin{o.at("lat"), o.at("lon"), o.at("alt_m")};
  const ImportedMesh m = import_meshes(config);
  std::vector<test::Tri> tris;
  for (std::size_t k = 0; k < m.mesh.triangles.size(); ++k) tris.push_back(m.mesh.triangle(k));
  recheck_mesh_plan(plan, tris);
  code = -1;
  const std::string checked = test::run_command(kCli + " check " + out, &code);
  INFO(checked);
  CHECK(code == 0);
}

TEST_CASE("warnings that name what to check: a point moved onto a flat roof, a class name that matches nothing", "[cli][mesh][ground][errors]") {
  TriangleMesh m;
  test::add_classed_quad(m, -100, -100, 100, 100, 0.0, 0.0, "Terrain");
  test::add_classed_box(m, {0, 40}, {8, 8}, 20.0, "Building");
  const std::string obj = test::write_mesh(m, "flat-roof", "obj");
  const nlohmann::json scenario = {
      {"format", "hangarplan.scenario/1"},
      {"world", {{"kind", "mesh"}, {"sources", {obj}}, {"ground", {"Terain", "Terrain"}}, {"origin", {{"lat", 47.0}, {"lon", 8.0}}}}},
      {"drone", {{"preset", "city-tile"}, {"radius_m", 0.5}}},
      {"hangars", {{{"id", "A"}, {"x_m", -60.0}, {"y_m", 0.0}}}},
      {"missions", {{{"id", "roof"}, {"start", {{"hangar", "A"}}}, {"goal", {{"xy_m", {0.0, 40.0}}}}}}}};
  const std::string path = test::temp_path("flat-roof.json");
  std::ofstream(path) << scenario.dump();
  const std::string out = test::temp_path("flat-roof-plan.json");
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + path + " -o " + out, &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK_THAT(log, Catch::Contains("missions[0].goal: the point is inside a building") && Catch::Contains("the roof of \"Building\" at z = 20.0 m, 20.0 m above the ground"));
  CHECK_THAT(log, Catch::Contains("world.ground[0]: \"Terain\" matches no class of the model; its classes are \"Terrain\", \"Building\""));
  const auto plan = nlohmann::json::parse(test::read_text(out));
  bool on_roof = false;
  for (const auto& h : plan.at("hangars")) on_roof = on_roof || (h.at("x_m") == 0.0 && h.at("y_m") == 40.0 && h.at("z_m") == 20.0);
  CHECK(on_roof);
  // The SVG draws the ground (the terrain's two triangles) apart from the house (floor and roof, two each).
  const std::string svg_path = test::temp_path("flat-roof.svg");
  test::run_command(kCli + " export " + out + " --format svg -o " + svg_path, &code);
  REQUIRE(code == 0);
  const std::string svg = test::read_text(svg_path);
  const std::size_t ground = svg.find("<g id=\"ground\""), buildings = svg.find("<g id=\"buildings\""), routes = svg.find("<g id=\"routes\"");
  REQUIRE(ground < buildings);
  REQUIRE(buildings < routes);
  auto polygons = [&](std::size_t from, std::size_t to) {
    std::size_t n = 0;
    for (std::size_t at = svg.find("<polygon", from); at < to; at = svg.find("<polygon", at + 1)) ++n;
    return n;
  };
  CHECK(polygons(ground, buildings) == 2);
  CHECK(polygons(buildings, routes) == 4);  // its floor, then its roof over it
}

namespace {

// The EGM96 geoid height N at a point, by PROJ's own command line tool (EGM96 heights to WGS 84
// ellipsoidal ones, through proj-data's egm96_15.gtx): h = H + N.
// Whether the KML holds a coordinate at this height (absolute, metres, as written to 3 decimals).
bool kml_has_height(const std::string& kml, double amsl_m) {
  char text[32];
  std::snprintf(text, sizeof text, ",%.3f<", amsl_m);
  return kml.find(text) != std::string::npos;
}

double cs2cs_geoid_m(double lat, double lon) {
  int code = -1;
  char command[256];
  std::snprintf(command, sizeof command, "echo '%.10f %.10f 0' | cs2cs -f %%.4f EPSG:4326+5773 EPSG:4979", lat, lon);
  const std::string out = test::run_command(command, &code);
  REQUIRE(code == 0);
  std::istringstream in(out);
  double la = 0.0, lo = 0.0, h = 0.0;
  in >> la >> lo >> h;
  return h;
}

}  // namespace

TEST_CASE("NYC heights: unknown above the sea as committed (no made-up sea level), and with alt_m GeoJSON is KML plus the geoid within 0.1 m",
          "[cli][mesh][city][export][geoid]") {
  const auto folder = test::city_or_skip("nyc_midtown_east");
  if (!folder) return;
  const std::string cache = test::temp_path("nyc-cache");
  // As committed: the tiles do not say how high Manhattan's ground is.
  const std::string path = test::nyc_midtown_east_scenario(*folder);
  const std::string plan = test::temp_path("nyc-noalt-plan.json");
  int code = -1;
  std::string log = test::run_command(kCli + " plan " + path + " -o " + plan + " --cache-dir " + cache, &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK_THAT(log, Catch::Contains("world.origin.alt_m"));
  CHECK(nlohmann::json::parse(test::read_text(plan)).at("world").at("origin").at("alt_m").is_null());
  log = test::run_command(kCli + " export " + plan + " --format geojson -o " + test::temp_path("nyc-noalt.geojson"), &code);
  REQUIRE(code == 0);
  const auto flat = nlohmann::json::parse(test::read_text(test::temp_path("nyc-noalt.geojson")));
  for (const auto& f : flat.at("features")) {
    const auto& c = f.at("geometry").at("coordinates");
    CHECK((f.at("geometry").at("type") == "Point" ? c.size() : c[0].size()) == 2);  // no third coordinate it cannot know
  }
  log = test::run_command(kCli + " export " + plan + " --format kml -o " + test::temp_path("nyc-noalt.kml"), &code);
  REQUIRE(code == 0);
  const std::string kml = test::read_text(test::temp_path("nyc-noalt.kml"));
  CHECK(kml.find("relativeToGround") != std::string::npos);
  CHECK(kml.find("absolute") == std::string::npos);
  for (const char* format : {"qgc", "wpl", "f3548"}) {
    INFO(format);
    log = test::run_command(kCli + " export " + plan + " --format " + format + " -o " + test::temp_path(std::string("nyc-noalt-") + format), &code);
    CHECK(code == 2);
    CHECK_THAT(log, Catch::Contains("world.origin.alt_m"));
    CHECK_FALSE(std::filesystem::exists(test::temp_path(std::string("nyc-noalt-") + format)));
  }

  // A user who knows the ground's height gives it; then GeoJSON (ellipsoid) = KML (mean sea level) + N.
  auto scenario = nlohmann::json::parse(test::read_text(path));
  scenario["world"]["origin"]["alt_m"] = 25.0;
  const std::string with_alt = test::temp_path("nyc-alt.json");
  std::ofstream(with_alt) << scenario.dump();
  const std::string plan2 = test::temp_path("nyc-alt-plan.json");
  REQUIRE(test::run_command(kCli + " plan " + with_alt + " -o " + plan2 + " --cache-dir " + cache, &code).find("world.origin.alt_m") == std::string::npos);
  REQUIRE(code == 0);
  test::run_command(kCli + " export " + plan2 + " --format geojson -o " + test::temp_path("nyc-alt.geojson"), &code);
  REQUIRE(code == 0);
  test::run_command(kCli + " export " + plan2 + " --format kml -o " + test::temp_path("nyc-alt.kml"), &code);
  REQUIRE(code == 0);
  const auto doc = nlohmann::json::parse(test::read_text(test::temp_path("nyc-alt.geojson")));
  const auto planned = nlohmann::json::parse(test::read_text(plan2));
  std::map<std::string, nlohmann::json> hangars;
  for (const auto& h : planned.at("hangars")) hangars[h.at("id")] = h;
  std::size_t points = 0;
  for (const auto& f : doc.at("features")) {
    if (f.at("geometry").at("type") != "Point") continue;
    const auto& c = f.at("geometry").at("coordinates");
    const double amsl = 25.0 + hangars.at(f.at("properties").at("id")).at("z_m").get<double>();
    CHECK(c[2].get<double>() == Approx(amsl + cs2cs_geoid_m(c[1], c[0])).margin(0.1));
    CHECK(kml_has_height(test::read_text(test::temp_path("nyc-alt.kml")), amsl));
    ++points;
  }
  CHECK(points == planned.at("hangars").size());
}

TEST_CASE("a pad on a Delft roof, exported to GeoJSON, is where PROJ's cs2cs puts the roof of the CityJSON, within 2 m", "[cli][mesh][crs][city][export]") {
  const auto delft = test::city_or_skip("delft");
  if (!delft) return;
  // The largest flat roof of the file's buildings (LoD1: each solid's highest face), in RD New + NAP.
  const auto doc = nlohmann::json::parse(test::read_text(*delft + "/delft.city.json"));
  const auto& t = doc.at("transform");
  auto vertex = [&](std::size_t i) {
    std::array<double, 3> p{};
    for (int k = 0; k < 3; ++k) p[k] = doc.at("vertices")[i][k].get<double>() * t.at("scale")[k].get<double>() + t.at("translate")[k].get<double>();
    return p;
  };
  double best_area = 0.0;
  std::array<double, 3> roof{};
  for (const auto& [id, object] : doc.at("CityObjects").items()) {
    if (object.at("type") != "Building") continue;
    for (const auto& g : object.at("geometry")) {
      if (g.at("type") != "Solid") continue;
      for (const auto& surface : g.at("boundaries")[0]) {
        const auto& ring = surface[0];
        double area = 0.0, x = 0.0, y = 0.0, z_lo = 1e9, z_hi = -1e9;
        for (std::size_t k = 0; k < ring.size(); ++k) {
          const auto a = vertex(ring[k]), b = vertex(ring[(k + 1) % ring.size()]);
          area += a[0] * b[1] - b[0] * a[1];
          x += a[0] / ring.size();
          y += a[1] / ring.size();
          z_lo = std::min(z_lo, a[2]);
          z_hi = std::max(z_hi, a[2]);
        }
        area = std::fabs(area) / 2.0;
        if (z_hi - z_lo < 0.01 && z_lo > 5.0 && area > best_area) {  // flat, and a roof rather than a floor
          best_area = area;
          roof = {x, y, z_lo};
        }
      }
    }
  }
  REQUIRE(best_area > 100.0);
  const auto [lat, lon] = cs2cs_lat_lon("EPSG:7415", roof[0], roof[1]);
  // A hangar listed at the roof's [lon, lat], its pad put on whatever the model has there.
  auto scenario = nlohmann::json::parse(test::read_text(std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/delft_cityjson.json"));
  scenario["world"]["sources"] = {*delft + "/delft.city.json"};
  scenario["hangars"] = {{"spacing_m", 150.0}, {"pads", 2}};
  scenario["missions"][0]["goal"] = {{"lonlat", {lon, lat}}};
  const std::string path = test::temp_path("delft-roof.json");
  std::ofstream(path) << scenario.dump();
  const std::string plan = test::temp_path("delft-roof-plan.json");
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + path + " -o " + plan + " --cache-dir " + test::temp_path("delft-cache"), &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK_THAT(log, Catch::Contains("missions[0].goal: the point is inside a building") && Catch::Contains("the roof of \"Building\""));
  test::run_command(kCli + " export " + plan + " --format geojson -o " + test::temp_path("delft-roof.geojson"), &code);
  REQUIRE(code == 0);
  const auto planned = nlohmann::json::parse(test::read_text(plan));
  const std::string goal = planned.at("missions")[0].at("hangar_sequence").back();
  bool found = false;
  const auto exported = nlohmann::json::parse(test::read_text(test::temp_path("delft-roof.geojson")));
  for (const auto& f : exported.at("features")) {
    if (f.at("geometry").at("type") != "Point" || f.at("properties").at("id").get<std::string>() != goal) continue;
    found = true;
    const auto& c = f.at("geometry").at("coordinates");
    const double north_m = (c[1].get<double>() - lat) * 111320.0, east_m = (c[0].get<double>() - lon) * 111320.0 * std::cos(lat * M_PI / 180.0);
    CHECK(std::hypot(north_m, east_m) < 2.0);
    // On the roof: NAP (mean sea level) height of the file plus the geoid, by PROJ's tool.
    CHECK(c[2].get<double>() == Approx(roof[2] + cs2cs_geoid_m(lat, lon)).margin(2.0));
  }
  CHECK(found);
}

TEST_CASE("generated hangars never stand on water nor where the model has no data", "[mesh][ground][hangars]") {
  // Terrain over the west half, a lake over the east quarter, nothing in between (no data).
  TriangleMesh m;
  test::add_classed_quad(m, -200, -100, 0, 100, 0.0, 0.0, "Terrain");
  test::add_classed_quad(m, 100, -100, 200, 100, 0.0, 0.0, "WaterBody");
  const std::string obj = test::write_mesh(m, "lake", "obj");
  const nlohmann::json doc = {
      {"format", "hangarplan.scenario/1"},
      {"world", {{"kind", "mesh"}, {"sources", {obj}}, {"origin", {{"lat", 47.0}, {"lon", 8.0}, {"alt_m", 400.0}}}}},
      {"drone", {{"preset", "city-tile"}, {"radius_m", 0.5}}},
      {"hangars", {{"spacing_m", 60.0}}},
      {"missions", {{{"id", "m"}, {"start", {{"xy_m", {-180.0, 0.0}}}}, {"goal", {{"xy_m", {-20.0, 0.0}}}}}}}};
  const std::string path = test::temp_path("lake.json");
  std::ofstream(path) << doc.dump();
  const auto world = mesh_world(load_scenario(path));
  REQUIRE(world->hangars().size() > 2);
  for (const Hangar& h : world->hangars()) {
    INFO(h.id << " at " << h.position_m.x << ", " << h.position_m.y);
    CHECK(world->ground().cover_at(h.xy()) == GroundCover::land);
  }
  // The candidates were there to take: the lake and the gap are not empty of lattice points.
  CHECK(world->ground().share(GroundCover::water) > 0.1);
  CHECK(world->ground().share(GroundCover::none) > 0.1);
}
