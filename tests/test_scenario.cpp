#include <catch2/catch.hpp>

#include <fstream>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/planning/grid_plan_world.h"
#include "support/plan_check.h"

using namespace hp;

namespace {

const std::string kPaper = std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/paper.json";

std::string write_scenario(const std::string& name, const nlohmann::json& doc) {
  const std::string path = test::temp_path(name);
  std::ofstream(path) << doc.dump(1);
  return path;
}

nlohmann::json paper() { return nlohmann::json::parse(test::read_text(kPaper)); }

// Loads and sets up a scenario, returning the error message (empty if it loaded).
std::string error_of(const nlohmann::json& doc) {
  const std::string path = write_scenario("bad.json", doc);
  try {
    const Scenario s = load_scenario(path);
    if (const GridSpec* g = s.grid()) build_grid_world(s, *g);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("the paper scenario loads with its parameters", "[scenario]") {
  const Scenario s = load_scenario(kPaper);
  CHECK(s.grid()->rows == 50);
  CHECK(s.grid()->cols == 50);
  CHECK(s.grid()->cell_m == 2000.0);
  CHECK(s.grid()->building_counts == std::map<int, int>{{30, 275}, {60, 150}, {90, 50}, {120, 25}});
  CHECK(s.drone.range_m() == 24000.0);
  CHECK(s.drone.charge_range_m() == Approx(20400.0));
  REQUIRE(s.missions.size() == 4);
  CHECK(s.missions[0].start.cell == Cell{1, 39});
  CHECK(s.missions[3].goal.cell == Cell{25, 0});
}

TEST_CASE("scenario errors name the key path and what was expected", "[scenario][errors]") {
  auto doc = paper();
  doc["wolrd"] = 1;
  CHECK_THAT(error_of(doc), Catch::Contains("wolrd") && Catch::Contains("unknown key"));

  doc = paper();
  doc["missions"][2]["goal"]["cell"] = {51, 3};
  CHECK_THAT(error_of(doc), Catch::Contains("missions[2].goal.cell[0]") && Catch::Contains("[1, 50]"));

  doc = paper();
  doc["world"].erase("cell_m");
  CHECK_THAT(error_of(doc), Catch::Contains("world") && Catch::Contains("missing key \"cell_m\""));

  doc = paper();
  doc["drone"]["speed_mps"] = "fast";
  CHECK_THAT(error_of(doc), Catch::Contains("drone.speed_mps") && Catch::Contains("expected a number"));

  doc = paper();
  doc["drone"]["endurance_s"] = 0;
  CHECK_THAT(error_of(doc), Catch::Contains("drone.endurance_s") && Catch::Contains("positive"));

  doc = paper();
  doc["missions"][1]["id"] = "1";
  CHECK_THAT(error_of(doc), Catch::Contains("missions[1].id") && Catch::Contains("duplicate"));

  doc = paper();
  doc["missions"][0]["goal"] = doc["missions"][0]["start"];
  CHECK_THAT(error_of(doc), Catch::Contains("missions[0].goal") && Catch::Contains("equals the start"));

  doc = paper();
  doc["layers_m"] = {30, 60, 150};
  CHECK_THAT(error_of(doc), Catch::Contains("layers_m[2]"));

  doc = paper();
  doc["layers_m"] = {60, 30};
  CHECK_THAT(error_of(doc), Catch::Contains("layers_m[1]") && Catch::Contains("increasing"));

  doc = paper();
  doc["world"]["buildings"] = {{"30", 2600}};
  CHECK_THAT(error_of(doc), Catch::Contains("world.buildings") && Catch::Contains("2500 cells"));

  doc = paper();
  doc["world"]["buildings"] = {{"45", 10}};
  CHECK_THAT(error_of(doc), Catch::Contains("world.buildings.45"));

  doc = paper();
  doc["format"] = "hangarplan.scenario/9";
  CHECK_THAT(error_of(doc), Catch::Contains("format"));

  doc = paper();
  doc["missions"][0]["layer_m"] = 45;
  CHECK_THAT(error_of(doc), Catch::Contains("missions[0].layer_m"));
}

TEST_CASE("explicit heights are checked and hangars may not stand in buildings", "[scenario][errors]") {
  nlohmann::json doc = {{"format", "hangarplan.scenario/1"},
                        {"world", {{"kind", "grid"}, {"rows", 2}, {"cols", 3}, {"cell_m", 100.0},
                                   {"heights_m", {{0, 30, 0}, {0, 60, 0}}}}},
                        {"hangars", {{{"id", "A"}, {"cell", {1, 1}}}, {{"id", "B"}, {"cell", {2, 3}}}}},
                        {"missions", {{{"id", "m"}, {"start", {{"hangar", "A"}}}, {"goal", {{"hangar", "B"}}}}}}};
  CHECK(error_of(doc).empty());

  auto bad = doc;
  bad["world"]["heights_m"][1][2] = 45;
  CHECK_THAT(error_of(bad), Catch::Contains("world.heights_m[1][2]"));
  bad = doc;
  bad["world"]["heights_m"][1] = {0, 0};
  CHECK_THAT(error_of(bad), Catch::Contains("world.heights_m[1]") && Catch::Contains("expected 3 values"));
  bad = doc;
  bad["hangars"][1]["cell"] = {2, 2};
  CHECK_THAT(error_of(bad), Catch::Contains("hangars[1]") && Catch::Contains("60 m building"));
  bad = doc;
  bad["missions"][0]["goal"] = {{"hangar", "C"}};
  CHECK_THAT(error_of(bad), Catch::Contains("missions[0].goal.hangar") && Catch::Contains("unknown hangar"));
  bad = doc;
  bad["missions"][0]["goal"] = {{"xy_m", {500.0, 10.0}}};
  CHECK_THAT(error_of(bad), Catch::Contains("missions[0].goal.xy_m") && Catch::Contains("outside the map"));
}

TEST_CASE("a listed network with a new endpoint gives the endpoint a hangar", "[scenario]") {
  nlohmann::json doc = {{"format", "hangarplan.scenario/1"},
                        {"world", {{"kind", "grid"}, {"rows", 2}, {"cols", 3}, {"cell_m", 100.0},
                                   {"heights_m", {{0, 30, 0}, {0, 60, 0}}}}},
                        {"hangars", {{{"id", "A"}, {"cell", {1, 1}}}}},
                        {"missions", {{{"id", "m"}, {"start", {{"hangar", "A"}}}, {"goal", {{"xy_m", {250.0, 150.0}}}}}}}};
  const Scenario s = load_scenario(write_scenario("new-end.json", doc));
  const GridBuild setup = build_grid_world(s, *s.grid());
  REQUIRE(setup.world->hangars().size() == 2);
  CHECK(setup.world->hangars()[1].xy() == Vec2{250.0, 150.0});
  CHECK(setup.mission_ends[0].start == 0);
  CHECK(setup.mission_ends[0].goal == 1);
}

TEST_CASE("the fleet's keys: epoch, separation, pads, each checked under its key path", "[scenario][fleet]") {
  nlohmann::json doc = paper();
  doc["epoch_utc"] = "2026-06-01T08:30:00+02:00";
  doc["fleet"] = {{"separation_m", 50.0}, {"vertical_separation_m", 10.0}, {"pad_turnaround_s", 120.0}, {"goal_dwell_s", 600.0}};
  doc["hangars"]["pads"] = 3;
  const Scenario s = load_scenario(write_scenario("fleet.json", doc));
  CHECK(s.epoch_utc == "2026-06-01T08:30:00+02:00");
  CHECK(s.fleet.rules.separation_m == 50.0);
  CHECK(s.fleet.rules.vertical_separation_m == 10.0);
  CHECK(s.fleet.rules.pad_turnaround_s == 120.0);
  CHECK(s.fleet.goal_dwell_s == 600.0);
  CHECK(s.hangars.pads == 3);
  CHECK(load_scenario(kPaper).epoch_utc == "2026-01-01T00:00:00Z");
  for (const char* bad_time : {"2026-13-01T00:00:00Z", "2026-01-01 00:00:00Z", "2026-01-01T00:00:00", "yesterday"}) {
    nlohmann::json bad = doc;
    bad["epoch_utc"] = bad_time;
    CHECK_THAT(error_of(bad), Catch::Contains("epoch_utc") && Catch::Contains("RFC 3339"));
  }
  nlohmann::json bad = doc;
  bad["hangars"]["pads"] = 0;
  CHECK_THAT(error_of(bad), Catch::Contains("hangars.pads") && Catch::Contains("number of pads"));
  bad = doc;
  bad["fleet"]["separation"] = 30.0;
  CHECK_THAT(error_of(bad), Catch::Contains("fleet.separation") && Catch::Contains("unknown key"));
  bad = doc;
  bad["fleet"]["pad_turnaround_s"] = -1.0;
  CHECK_THAT(error_of(bad), Catch::Contains("fleet.pad_turnaround_s"));
  // The order missions are inserted in: priority by default, or release.
  CHECK(s.fleet.order == FleetOrder::priority);
  nlohmann::json by_release = doc;
  by_release["fleet"]["order"] = "release";
  CHECK(load_scenario(write_scenario("fleet-release.json", by_release)).fleet.order == FleetOrder::release);
  bad = doc;
  bad["fleet"]["order"] = "random";
  CHECK_THAT(error_of(bad), Catch::Contains("fleet.order") && Catch::Contains("\"priority\" or \"release\""));
}

TEST_CASE("random missions: drawn from the seed over the grid, at least min_distance_m apart, errors at their key", "[scenario][fleet]") {
  nlohmann::json doc = paper();
  doc["missions"] = {{"random", {{"count", 200}, {"release_window_s", 3600}, {"min_distance_m", 40000}}}};
  const std::string path = write_scenario("random.json", doc);
  const Scenario s = load_scenario(path);
  REQUIRE(s.missions.size() == 200);
  CHECK(s.missions.front().id == "r0");
  CHECK(s.missions.back().id == "r199");
  double latest = 0.0;
  for (const MissionSpec& m : s.missions) {
    const Cell a = *m.start.cell, b = *m.goal.cell;
    CHECK(std::hypot(a.row - b.row, a.col - b.col) * 2000.0 >= 40000.0);
    CHECK((a.row >= 0 && a.row < 50 && b.col >= 0 && b.col < 50));
    CHECK(m.release_s >= 0.0);
    CHECK(m.release_s <= 3600.0);
    latest = std::max(latest, m.release_s);
  }
  CHECK(latest > 3000.0);  // spread over the window, not bunched at its start
  // The same file, the same missions; another seed, others.
  const Scenario again = load_scenario(path);
  CHECK(again.missions[17].start.cell->row == s.missions[17].start.cell->row);
  CHECK(again.missions[17].release_s == s.missions[17].release_s);
  doc["seed"] = 8;
  const Scenario other = load_scenario(write_scenario("random8.json", doc));
  CHECK(std::any_of(other.missions.begin(), other.missions.end(), [&, k = 0](const MissionSpec& m) mutable {
    return m.start.cell->row != s.missions[k++].start.cell->row;
  }));

  doc["missions"]["random"]["min_distance_m"] = 200000;  // more than the 139 km diagonal
  CHECK_THAT(error_of(doc), Catch::Contains("missions.random") && Catch::Contains("diagonal"));
  doc["missions"]["random"]["min_distance_m"] = 1000;
  doc["missions"]["random"]["count"] = 0;
  CHECK_THAT(error_of(doc), Catch::Contains("missions.random.count"));
  doc["missions"] = {{"randm", {{"count", 3}}}};
  CHECK_THAT(error_of(doc), Catch::Contains("randm"));
}

TEST_CASE("the docked drone preset: a Matrice 30's speed and endurance, a reserve and the physical charging profile", "[scenario]") {
  auto doc = paper();
  doc["drone"] = {{"preset", "docked"}};
  doc.erase("charging");
  Scenario s = load_scenario(write_scenario("docked.json", doc));
  CHECK(s.drone.speed_mps == 15.0);
  CHECK(s.drone.endurance_s == 2460.0);
  CHECK(s.drone.range_m() == 36900.0);
  CHECK(s.charging.preset == ChargingPreset::physical);
  CHECK(s.charging.reserve_soc == 0.25);
  // The scenario's own keys win over the preset's.
  doc["drone"]["speed_mps"] = 12.0;
  doc["charging"] = {{"reserve_soc", 0.1}, {"preset", "paper"}};
  s = load_scenario(write_scenario("docked2.json", doc));
  CHECK(s.drone.speed_mps == 12.0);
  CHECK(s.charging.reserve_soc == 0.1);
  CHECK(s.charging.preset == ChargingPreset::paper);
  doc["drone"] = {{"preset", "docking"}};
  CHECK_THROWS_WITH(load_scenario(write_scenario("docked3.json", doc)), Catch::Contains("drone.preset") && Catch::Contains("docked"));
}
