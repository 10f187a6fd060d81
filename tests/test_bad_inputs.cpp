// The table of bad inputs: each case gives the command a bad file (scenario, heights, mesh or plan)
// and asserts the exit code, the file or key path in the message, and that no output exists after.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>

#include "hangarplan/geometry/city_generator.h"
#include "support/mesh_files.h"
#include "support/plan_check.h"

using namespace hp;
using json = nlohmann::json;

namespace {

const std::string kCli = HANGARPLAN_CLI;
const std::string kPaper = std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/paper.json";

json paper() { return json::parse(test::read_text(kPaper)); }

json small_grid() {
  return {{"format", "hangarplan.scenario/1"},
          {"world", {{"kind", "grid"}, {"rows", 2}, {"cols", 3}, {"cell_m", 100.0}, {"heights_m", {{0, 30, 0}, {0, 60, 0}}}}},
          {"drone", {{"speed_mps", 10.0}, {"endurance_s", 100.0}}},
          {"hangars", {{{"id", "A"}, {"cell", {1, 1}}}, {{"id", "B"}, {"cell", {2, 3}}}}},
          {"missions", {{{"id", "m"}, {"start", {{"hangar", "A"}}}, {"goal", {{"hangar", "B"}}}}}}};
}

std::string box_stl() {
  const std::string path = test::temp_path("bad-box.stl");
  TriangleMesh m;
  add_box(m, {0, 0}, {10, 10}, 0.0, 0.0, 40.0);
  // The ground the hangars stand on, so that the model covers them.
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (const Vec3 v : {Vec3{-100, -100, 0}, Vec3{100, -100, 0}, Vec3{100, 100, 0}, Vec3{-100, 100, 0}}) m.vertices.push_back(v);
  m.triangles.push_back({base, base + 1, base + 2});
  m.triangles.push_back({base, base + 2, base + 3});
  write_binary_stl(m, path);
  return path;
}

// Terrain, a pond on it, a house with a flat roof and one with a pitched roof, as OBJ materials.
std::string classed_obj() {
  TriangleMesh m;
  test::add_classed_quad(m, -100, -100, 100, 100, 0.0, 0.0, "Terrain");
  test::add_classed_quad(m, 50, -20, 100, 20, 0.2, 0.2, "Water");
  for (const double y : {40.0, -40.0}) test::add_classed_box(m, {0, y}, {8, 8}, 20.0, "Building");
  test::add_classed_quad(m, -8, -48, 8, -32, 20.0, 26.0, "Building");  // the southern house's pitched roof, above its flat top
  return test::write_mesh(m, "classed", "obj");
}

json mesh_scenario(const std::string& source) {
  return {{"format", "hangarplan.scenario/1"},
          {"world", {{"kind", "mesh"}, {"sources", {source}}, {"resolution_m", 1.0}, {"lattice_m", 5.0}}},
          {"drone", {{"preset", "city-tile"}, {"radius_m", 0.5}}},
          {"hangars", {{{"id", "A"}, {"x_m", -40.0}, {"y_m", 0.0}}, {{"id", "B"}, {"x_m", 40.0}, {"y_m", 0.0}}}},
          {"missions", {{{"id", "m"}, {"start", {{"hangar", "A"}}}, {"goal", {{"hangar", "B"}}}}}}};
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = test::temp_path(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string good_plan() {
  static std::string path;
  if (path.empty()) {
    path = test::temp_path("good-plan.json");
    int code = -1;
    test::run_command(kCli + " plan " + kPaper + " -o " + path, &code);
  }
  return path;
}

struct Case {
  std::string name;
  std::function<std::string()> make;  // writes the bad input, returns the command's arguments before "-o OUT"
  int exit_code;
  std::vector<std::string> message;
};

std::string plan_of(const std::string& name, const json& doc) { return "plan " + write(name + ".json", doc.dump()); }
std::string plan_text(const std::string& name, const std::string& text) { return "plan " + write(name + ".json", text); }
std::string with(const std::string& name, const std::function<void(json&)>& edit) {
  json doc = paper();
  edit(doc);
  return plan_of(name, doc);
}
std::string with_grid(const std::string& name, const std::function<void(json&)>& edit) {
  json doc = small_grid();
  edit(doc);
  return plan_of(name, doc);
}
std::string with_mesh(const std::string& name, const std::string& source, const std::function<void(json&)>& edit) {
  json doc = mesh_scenario(source);
  edit(doc);
  return plan_of(name, doc) + " --cache-dir " + test::temp_path("bad-cache");
}
std::string export_of(const std::string& name, const std::function<void(json&)>& edit) {
  json doc = json::parse(test::read_text(good_plan()));
  edit(doc);
  return "export " + write(name + ".json", doc.dump()) + " --format geojson";
}

}  // namespace

TEST_CASE("bad inputs: exit code, where in the message, and no output left", "[errors][table]") {
  const std::vector<Case> cases = {
      // Scenario files.
      {"missing file", [] { return std::string("plan /nonexistent/scenario.json"); }, 2, {"/nonexistent/scenario.json", "cannot open"}},
      {"broken JSON", [] { return plan_text("broken", "{\n \"format\": \"hangarplan.scenario/1\",\n \"seed\": }\n"); }, 2, {"broken.json", "line 3", "invalid JSON"}},
      {"top level array", [] { return plan_text("array", "[1, 2]"); }, 2, {"array.json", "expected an object"}},
      {"unknown key", [] { return with("unknown", [](json& d) { d["wolrd"] = 1; }); }, 2, {"wolrd", "unknown key"}},
      {"wrong format", [] { return with("format", [](json& d) { d["format"] = "other/1"; }); }, 2, {"format", "hangarplan.scenario/1"}},
      {"missing world", [] { return with("noworld", [](json& d) { d.erase("world"); }); }, 2, {"missing key \"world\""}},
      {"bad world kind", [] { return with("kind", [](json& d) { d["world"]["kind"] = "voxels"; }); }, 2, {"world.kind"}},
      {"zero rows", [] { return with("rows", [](json& d) { d["world"]["rows"] = 0; }); }, 2, {"world.rows"}},
      {"negative cell", [] { return with("cell", [](json& d) { d["world"]["cell_m"] = -5; }); }, 2, {"world.cell_m", "positive"}},
      {"cell as text", [] { return with("celltext", [](json& d) { d["world"]["cell_m"] = "2 km"; }); }, 2, {"world.cell_m", "expected a number"}},
      {"too many buildings", [] { return with("buildings", [](json& d) { d["world"]["buildings"]["30"] = 2400; }); }, 2, {"world.buildings", "cells"}},
      {"building height not a layer", [] { return with("b45", [](json& d) { d["world"]["buildings"]["45"] = 3; }); }, 2, {"world.buildings.45"}},
      {"layers not increasing", [] { return with("layers", [](json& d) { d["layers_m"] = {30, 90, 60}; }); }, 2, {"layers_m[2]", "increasing"}},
      {"layer over the ceiling", [] { return with("ceiling", [](json& d) { d["layers_m"] = {30, 60, 90, 150}; }); }, 2, {"layers_m[3]", "120"}},
      {"zero speed", [] { return with("speed", [](json& d) { d["drone"]["speed_mps"] = 0; }); }, 2, {"drone.speed_mps", "positive"}},
      {"negative endurance", [] { return with("endurance", [](json& d) { d["drone"]["endurance_s"] = -1; }); }, 2, {"drone.endurance_s"}},
      {"charge factor over 1", [] { return with("factor", [](json& d) { d["drone"]["charge_range_factor"] = 1.5; }); }, 2, {"drone.charge_range_factor"}},
      {"SOC thresholds out of order", [] { return with("thresholds", [](json& d) { d["charging"]["thresholds"] = {0.9, 0.7}; }); }, 2, {"charging", "thresholds"}},
      {"unknown strategy", [] { return with("strategy", [](json& d) { d["charging"]["strategy"] = "FAST"; }); }, 2, {"charging.strategy", "FAST"}},
      {"reserve of a full battery", [] { return with("reserve", [](json& d) { d["charging"]["reserve_soc"] = 1.0; }); }, 2, {"charging.reserve_soc"}},
      {"no missions", [] { return with("nomissions", [](json& d) { d["missions"] = json::array(); }); }, 2, {"missions", "at least one"}},
      {"start off the map", [] { return with("offmap", [](json& d) { d["missions"][0]["start"]["cell"] = {0, 3}; }); }, 2, {"missions[0].start.cell[0]"}},
      {"goal equals start", [] { return with("same", [](json& d) { d["missions"][2]["goal"] = d["missions"][2]["start"]; }); }, 2, {"missions[2].goal", "equals the start"}},
      {"duplicate mission id", [] { return with("dupid", [](json& d) { d["missions"][3]["id"] = "2"; }); }, 2, {"missions[3].id", "duplicate"}},
      {"endpoint given twice", [] { return with("twice", [](json& d) { d["missions"][0]["start"]["xy_m"] = {1.0, 1.0}; }); }, 2, {"missions[0].start", "exactly one"}},
      {"infinite number", [] { return plan_text("inf", test::read_text(kPaper).replace(test::read_text(kPaper).find("2000.0"), 6, "1e999")); }, 2, {"inf.json"}},
      {"negative seed", [] { return with("seed", [](json& d) { d["seed"] = -3; }); }, 2, {"seed"}},
      {"pinned layer not a layer", [] { return with("pin", [](json& d) { d["missions"][1]["layer_m"] = 45; }); }, 2, {"missions[1].layer_m"}},
      // Explicit heights.
      {"heights row too short", [] { return with_grid("short", [](json& d) { d["world"]["heights_m"][1] = {0, 0}; }); }, 2, {"world.heights_m[1]", "expected 3 values"}},
      {"height not a layer", [] { return with_grid("h45", [](json& d) { d["world"]["heights_m"][0][1] = 45; }); }, 2, {"world.heights_m[0][1]"}},
      {"height not an integer", [] { return with_grid("hfrac", [](json& d) { d["world"]["heights_m"][0][0] = 0.5; }); }, 2, {"world.heights_m[0][0]", "integer"}},
      {"too few rows", [] { return with_grid("rowsmissing", [](json& d) { d["world"]["heights_m"].erase(1); }); }, 2, {"world.heights_m", "expected 2 rows"}},
      {"hangar in a building", [] { return with_grid("inbuilding", [](json& d) { d["hangars"][1]["cell"] = {2, 2}; }); }, 2, {"hangars[1]", "60 m building"}},
      {"unknown hangar", [] { return with_grid("nohangar", [](json& d) { d["missions"][0]["goal"]["hangar"] = "Z"; }); }, 2, {"missions[0].goal.hangar", "unknown hangar"}},
      {"duplicate hangar id", [] { return with_grid("duphangar", [](json& d) { d["hangars"][1]["id"] = "A"; }); }, 2, {"hangars[1].id", "duplicate"}},
      // Mesh files and mesh worlds.
      {"mesh file missing", [] { return with_mesh("nomesh", "/nonexistent/city.stl", [](json&) {}); }, 2, {"world.sources", "/nonexistent/city.stl"}},
      {"mesh source a folder", [] { return with_mesh("meshfolder", std::filesystem::temp_directory_path().string(), [](json&) {}); }, 2, {"world.sources[0]", "is a folder"}},
      {"empty mesh file", [] { return with_mesh("emptymesh", write("empty.stl", ""), [](json&) {}); }, 2, {"empty.stl", "empty"}},
      {"garbage mesh", [] { return with_mesh("garbage", write("garbage.glb", std::string(300, '\x07')), [](json&) {}); }, 2, {"garbage.glb", "assimp cannot read"}},
      {"truncated STL", [] {
         const std::string full = test::read_text(box_stl());
         return with_mesh("truncated", write("truncated.stl", full.substr(0, 84 + 50 * 3 + 17)), [](json&) {});
       }, 2, {"truncated.stl"}},
      {"NaN vertices only", [] { return with_mesh("nan", write("nan.obj", "v nan 0 0\nv 1 nan 0\nv 0 1 nan\nf 1 2 3\n"), [](json&) {}); }, 2, {"nan.obj", "no triangles"}},
      {"huge vertices", [] { return with_mesh("huge", write("huge.obj", "v 0 0 0\nv 1e9 0 0\nv 0 1e9 50\nf 1 2 3\n"), [](json&) {}); }, 2, {"world.scale", "wider than 100 km"}},
      {"memory budget below what the world keeps", [] { return with_mesh("budget", box_stl(), [](json&) {}) + " --max-memory 0.1"; }, 2,
       {"budget.json", "--max-memory", "the ground model", "give --max-memory 0.3"}},
      {"memory budget not a number", [] { return with_mesh("budgetnan", box_stl(), [](json&) {}) + " --max-memory nan"; }, 2, {"--max-memory", "positive"}},
      {"tile memory negative", [] { return with_mesh("tilemem", box_stl(), [](json&) {}) + " --tile-memory inf"; }, 2, {"--tile-memory", "positive"}},
      {"millimetres read as metres", [] { return with_mesh("mm", box_stl(), [](json& d) { d["world"]["scale"] = 20000.0; }); }, 2, {"world.scale", "wider than 100 km", "0.001 for millimetres"}},
      {"a scene smaller than a house", [] { return with_mesh("tiny", box_stl(), [](json& d) { d["world"]["scale"] = 0.001; }); }, 2, {"world.scale", "smaller than a house"}},
      {"level of detail not a number", [] { return with_mesh("lod", box_stl(), [](json& d) { d["world"]["lod"] = "high"; }); }, 2, {"world.lod", "level of detail"}},
      {"CityJSON index out of range", [] {
         return with_mesh("cjindex", write("bad.city.json", "{\"type\":\"CityJSON\",\"version\":\"2.0\",\"CityObjects\":{\"b\":{\"type\":\"Building\",\"geometry\":"
                                                          "[{\"type\":\"MultiSurface\",\"lod\":\"1\",\"boundaries\":[[[0,1,7]]]}]}},\"vertices\":[[0,0,0],[50,0,0],[0,50,20]]}"),
                          [](json&) {});
       }, 2, {"bad.city.json", "CityObjects.b.geometry[0].boundaries[0][0][2]", "below 3"}},
      {"mesh endpoint off the model", [] { return with_mesh("offmodel", box_stl(), [](json& d) { d["missions"][0]["goal"] = {{"xy_m", {5000.0, 0.0}}}; }); }, 2, {"missions[0].goal.xy_m", "outside the map", "the model covers"}},
      {"listed hangar off the model", [] { return with_mesh("hangaroff", box_stl(), [](json& d) { d["hangars"][1]["x_m"] = -900.0; }); }, 2, {"hangars[1]", "outside the map"}},
      {"WGS 84 point without an origin", [] { return with_mesh("lonlat", box_stl(), [](json& d) { d["missions"][0]["goal"] = {{"lonlat", {4.36, 52.01}}}; }); }, 2, {"missions[0].goal.lonlat", "world.origin"}},
      {"latitude first", [] { return with_mesh("latlon", box_stl(), [](json& d) { d["missions"][0]["goal"] = {{"lonlat", {52.01, 94.36}}}; }); }, 2, {"missions[0].goal.lonlat[1]", "[lon, lat]"}},
      {"unknown CRS", [] { return with_mesh("crs", box_stl(), [](json& d) { d["world"]["crs"] = "EPSG:999999"; }); }, 2, {"world.crs", "EPSG:999999"}},
      {"CRS with an offset", [] { return with_mesh("crsoffset", box_stl(), [](json& d) { d["world"]["crs"] = "EPSG:7415"; d["world"]["offset_m"] = {1, 2, 0}; }); }, 2, {"world.offset_m", "remove offset_m"}},
      {"geographic CRS for a mesh", [] { return with_mesh("crs4326", box_stl(), [](json& d) { d["world"]["crs"] = "EPSG:4326"; }); }, 2, {"world.crs", "geographic"}},
      {"CityJSON too old", [] {
         return with_mesh("cjold", write("old.city.json", "{\"type\":\"CityJSON\",\"version\":\"0.6\",\"CityObjects\":{},\"vertices\":[]}"), [](json&) {});
       }, 2, {"old.city.json", "version", "0.8, 0.9, 1.0, 1.1 and 2.0"}},
      {"CityJSON version the specification does not have", [] {
         return with_mesh("cj21", write("v21.city.json", "{\"type\":\"CityJSON\",\"version\":\"2.1\",\"CityObjects\":{},\"vertices\":[]}"), [](json&) {});
       }, 2, {"v21.city.json", "version", "\"2.1\""}},
      {"CityJSON transform with a zero scale", [] {
         return with_mesh("cjscale", write("flat.city.json", "{\"type\":\"CityJSON\",\"version\":\"2.0\",\"transform\":{\"scale\":[0.001,0.001,0],"
                                                            "\"translate\":[0,0,0]},\"CityObjects\":{},\"vertices\":[[0,0,0]]}"), [](json&) {});
       }, 2, {"flat.city.json", "transform.scale[2]", "flattens"}},
      {"CityJSON vertex not integers under a transform", [] {
         return with_mesh("cjfloat", write("float.city.json", "{\"type\":\"CityJSON\",\"version\":\"2.0\",\"transform\":{\"scale\":[0.001,0.001,0.001],"
                                                              "\"translate\":[0,0,0]},\"CityObjects\":{},\"vertices\":[[0,0,0],[1.5,0,0]]}"), [](json&) {});
       }, 2, {"float.city.json", "vertices[1]", "integers"}},
      {"CityJSON hole outside its outer ring", [] {
         return with_mesh("cjhole", write("hole.city.json", "{\"type\":\"CityJSON\",\"version\":\"2.0\",\"CityObjects\":{\"f\":{\"type\":\"LandUse\","
                                                            "\"geometry\":[{\"type\":\"MultiSurface\",\"lod\":\"1\",\"boundaries\":[[[0,1,2,3],[4,5,6,7]]]}]}},"
                                                            "\"vertices\":[[0,0,0],[10,0,0],[10,10,0],[0,10,0],[12,2,0],[18,2,0],[18,8,0],[12,8,0]]}"), [](json&) {});
       }, 2, {"hole.city.json", "CityObjects.f.geometry[0].boundaries[0][1]", "outside"}},
      {"zero clearance", [] { return with_mesh("clearance", box_stl(), [](json& d) { d["drone"]["radius_m"] = 0; d["drone"]["safety_margin_m"] = 0; }); }, 2, {"drone", "capsule"}},
      {"cell in a mesh world", [] { return with_mesh("meshcell", box_stl(), [](json& d) { d["missions"][0]["goal"] = {{"cell", {1, 1}}}; }); }, 2, {"missions[0].goal.cell", "grid worlds"}},
      {"hangar inside a building", [] { return with_mesh("meshinside", box_stl(), [](json& d) { d["hangars"][0]["x_m"] = 0.0; d["hangars"][0]["z_m"] = 5.0; }); }, 2, {"hangars[0]", "no free climb"}},
      {"mesh endpoint on water", [] { return with_mesh("onwater", classed_obj(), [](json& d) { d["missions"][0]["goal"] = {{"xy_m", {75.0, 0.0}}}; }); }, 2, {"missions[0].goal", "on water", "\"Water\""}},
      {"mesh endpoint under a pitched roof", [] { return with_mesh("pitched", classed_obj(), [](json& d) { d["missions"][0]["start"] = {{"xy_m", {0.0, -40.0}}}; }); }, 2, {"missions[0].start", "roof is not flat", "\"Building\""}},
      {"listed hangar on water", [] { return with_mesh("hangarwater", classed_obj(), [](json& d) { d["hangars"][1]["x_m"] = 80.0; }); }, 2, {"hangars[1]", "on water"}},
      {"obstacle classes empty", [] { return with_mesh("noobstacles", classed_obj(), [](json& d) { d["world"]["obstacles"] = json::array(); }); }, 2, {"world.obstacles", "list of class names"}},
      {"ground classes not a list", [] { return with_mesh("groundtext", classed_obj(), [](json& d) { d["world"]["ground"] = "Terrain"; }); }, 2, {"world.ground", "list of class names"}},
      {"no class selected", [] { return with_mesh("noclass", classed_obj(), [](json& d) { d["world"]["obstacles"] = {"Tree"}; d["world"]["ground"] = json::array(); }); }, 2, {"world.obstacles", "no triangle"}},
      {"flight surface finer than the voxels", [] { return with_mesh("groundstep", classed_obj(), [](json& d) { d["world"]["ground_step_m"] = 0.001; }); }, 2, {"world.ground_step_m", "finer than the voxels"}},
      {"tile not whole voxels", [] { return with_mesh("tilehalf", classed_obj(), [](json& d) { d["world"]["tile_m"] = 16.5; d["world"]["resolution_m"] = 1.0; }); }, 2, {"world.tile_m", "whole number of voxels"}},
      {"tile of a few voxels", [] { return with_mesh("tilesmall", classed_obj(), [](json& d) { d["world"]["tile_m"] = 4; }); }, 2, {"world.tile_m", "16 to 30000"}},
      {"unknown layers reference", [] { return with_mesh("reference", classed_obj(), [](json& d) { d["world"]["layers_reference"] = "sea"; }); }, 2, {"world.layers_reference", "\"ground\"", "\"datum\""}},
      {"mesh resolution zero", [] { return with_mesh("res0", box_stl(), [](json& d) { d["world"]["resolution_m"] = 0; }); }, 2, {"world.resolution_m"}},
      // Plan files read back by export.
      {"plan missing", [] { return std::string("export /nonexistent/plan.json --format kml"); }, 2, {"/nonexistent/plan.json"}},
      {"plan of another format", [] { return export_of("planformat", [](json& d) { d["format"] = "hangarplan.plan/9"; }); }, 2, {"format"}},
      {"plan waypoint not a point", [] { return export_of("planpoint", [](json& d) { d["missions"][0]["legs"][0]["waypoints_m"][1] = {1, 2}; }); }, 2, {"missions[0].legs[0].waypoints_m[1]"}},
      {"plan leg from an unknown hangar", [] { return export_of("planhangar", [](json& d) { d["missions"][0]["legs"][0]["from"] = "H999"; }); }, 2, {"missions[0].legs[0].from", "H999"}},
      {"plan leg unverified", [] { return export_of("planunverified", [](json& d) { d["missions"][2]["legs"][1]["verified"]["collision_free"] = false; }); }, 2, {"missions[2].legs[1].verified.collision_free"}},
      {"scenario epoch on 29 February of a common year", [] { return with("epochleap", [](json& d) { d["epoch_utc"] = "2026-02-29T08:00:00Z"; }); }, 2, {"epoch_utc", "RFC 3339"}},
      {"plan epoch not a date", [] { return export_of("planepoch", [](json& d) { d["epoch_utc"] = "2026-13-45T25:00:00Z"; }); }, 2, {"epoch_utc", "RFC 3339"}},
      {"plan epoch on 30 February", [] { return export_of("planfeb", [](json& d) { d["epoch_utc"] = "2026-02-30T00:00:00Z"; }); }, 2, {"epoch_utc", "2026-02-30"}},
      {"plan epoch yesterday", [] { return export_of("planyesterday", [](json& d) { d["epoch_utc"] = "yesterday"; }); }, 2, {"epoch_utc"}},
      {"plan waypoint 1e308 m away", [] { return export_of("planfar", [](json& d) { d["missions"][0]["legs"][0]["waypoints_m"][1][0] = 1e308; }); }, 2, {"missions[0].legs[0].waypoints_m[1][0]", "1e7 m"}},
      {"plan time 1e308 s", [] { return export_of("planlate", [](json& d) { d["missions"][0]["legs"][0]["times_s"][1] = 1e308; }); }, 2, {"missions[0].legs[0].times_s[1]", "1e9 s"}},
      {"plan speed 1e308", [] { return export_of("planfast", [](json& d) { d["drone"]["speed_mps"] = 1e308; }); }, 2, {"drone.speed_mps", "1000 m/s"}},
      {"plan booking at 1e300 s", [] { return export_of("planbooking", [](json& d) { d["pad_bookings"][0]["from_s"] = 1e300; }); }, 2, {"pad_bookings[0].from_s"}},
      {"plan hangar 1e20 m away", [] { return export_of("planhangarfar", [](json& d) { d["hangars"][0]["x_m"] = 1e20; }); }, 2, {"hangars[0].x_m"}},
      // Usage.
      {"unknown command", [] { return std::string("fly " + kPaper); }, 2, {}},
      {"seed not a number", [] { return std::string("plan " + kPaper + " --seed many"); }, 2, {"--seed"}},
  };
  REQUIRE(cases.size() >= 30);
  for (const Case& c : cases) {
    INFO("case: " << c.name);
    const std::string out = test::temp_path("bad-output-" + std::to_string(&c - cases.data()));
    std::filesystem::remove_all(out);
    int code = -1;
    const std::string log = test::run_command(kCli + " " + c.make() + " -o " + out, &code);
    INFO(log);
    CHECK(code == c.exit_code);
    for (const std::string& part : c.message) CHECK_THAT(log, Catch::Contains(part));
    CHECK_FALSE(std::filesystem::exists(out));
    CHECK(log.find("internal error") == std::string::npos);
  }
}
