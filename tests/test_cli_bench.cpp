#include <catch2/catch.hpp>

#include <algorithm>

#include <fstream>

#include <nlohmann/json.hpp>

#include "support/browser.h"
#include "support/city_data.h"
#include "support/plan_check.h"

// hangarbench end to end: its JSON, its progress (one updating line on a terminal, nothing in a log),
// and a leg over the drone's range counted as failed, as in a plan.

namespace {

const std::string kBench = HANGARPLAN_BENCH;
const std::string kCli = HANGARPLAN_CLI;
const std::string kSource = HANGARPLAN_SOURCE_DIR;

}  // namespace

TEST_CASE("hangarbench writes per-run JSON and keeps a log free of progress", "[bench][cli]") {
  const std::string json = hp::test::temp_path("bench.json");
  int code = -1;
  const std::string log = hp::test::run_command(
      kBench + " --scenario " + kSource + "/data/scenarios/paper.json --planners irrt,optimal --runs 3 --json " + json, &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK(log.find("run 1/") == std::string::npos);
  CHECK(log.find('\r') == std::string::npos);
  const auto doc = nlohmann::json::parse(hp::test::read_text(json));
  REQUIRE(doc.at("planners").size() == 2);
  for (const auto& p : doc.at("planners")) {
    CHECK(p.at("summary").at("success rate") == 1.0);
    CHECK(p.at("runs").size() == 3);
  }
}

TEST_CASE("hangarbench counts a leg longer than the range as a failed leg", "[bench][cli]") {
  // Two hangars 800 m apart on an empty map (range 1000 m, hops up to 850 m): at the 120 m layer the
  // climb and the descent make the leg 1040 m long.
  const nlohmann::json scenario = {
      {"format", "hangarplan.scenario/1"},
      {"world", {{"kind", "grid"}, {"rows", 10}, {"cols", 10}, {"cell_m", 100.0}, {"buildings", nlohmann::json::object()}}},
      {"drone", {{"speed_mps", 10.0}, {"endurance_s", 100.0}}},
      {"hangars", {{{"id", "A"}, {"cell", {5, 1}}}, {{"id", "B"}, {"cell", {5, 9}}}}},
      {"missions", {{{"id", "m"}, {"start", {{"hangar", "A"}}}, {"goal", {{"hangar", "B"}}}}}}};
  const std::string path = hp::test::temp_path("climbs.json");
  std::ofstream(path) << scenario.dump();
  const std::string json = hp::test::temp_path("climbs-bench.json");
  int code = -1;
  const std::string log = hp::test::run_command(kBench + " --scenario " + path + " --mission m --layer 120 --planners optimal,irrt --runs 2 --json " + json, &code);
  INFO(log);
  REQUIRE(code == 0);
  const auto doc = nlohmann::json::parse(hp::test::read_text(json));
  for (const auto& planner : doc.at("planners")) {
    const auto& summary = planner.at("summary");
    CHECK(summary.at("success rate") == 0.0);
    CHECK(summary.at("legs over range") == 2);
    CHECK(summary.at("longest leg km").get<double>() == Approx(1.04));
    for (const auto& run : planner.at("runs")) CHECK(run.at("solved") == false);
  }
}

TEST_CASE("hangarbench --fleet: isolated plans conflict, the baseline and the fleet planner do not, the fleet waits less, and plans no leg warm",
          "[bench][cli][fleet]") {
  const std::string json = hp::test::temp_path("fleet-bench.json");
  int code = -1;
  const std::string log =
      hp::test::run_command(kBench + " --fleet " + kSource + "/data/scenarios/paper_fleet40.json --runs 2 --json " + json, &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK(log.find("| ground-delay ") != std::string::npos);
  const auto doc = nlohmann::json::parse(hp::test::read_text(json));
  CHECK(doc.at("experiment").at("missions") == 40);
  const auto& methods = doc.at("methods");
  REQUIRE(methods.size() == 4);
  const auto& isolated = methods[0];
  const auto& baseline = methods[1];
  const auto& fleet = methods[2];
  const auto& warm = methods[3];
  CHECK(warm.at("method") == "fleet, legs stored");
  // The same plan from the leg store, and no leg planned for it.
  CHECK(warm.at("legs_planned") == 0);
  CHECK(warm.at("total_delay_s") == fleet.at("total_delay_s"));
  CHECK(warm.at("missions_planned") == fleet.at("missions_planned"));
  CHECK(isolated.at("method") == "isolated");
  CHECK(isolated.at("pad_conflicts").get<int>() + isolated.at("separation_conflicts").get<int>() > 0);
  CHECK(isolated.at("total_delay_s") == 0.0);
  for (const auto& m : {baseline, fleet}) {
    CHECK(m.at("missions_planned") == 40);
    CHECK(m.at("pad_conflicts") == 0);
    CHECK(m.at("separation_conflicts") == 0);
    CHECK(m.at("planning_times_s").size() == 2);
  }
  CHECK(fleet.at("total_delay_s").get<double>() < baseline.at("total_delay_s").get<double>());
  CHECK(fleet.at("max_delay_s").get<double>() <= baseline.at("max_delay_s").get<double>());
}

TEST_CASE("hangarbench --fleet --fleet-warm reads every method's legs from a plan's leg store and plans none", "[bench][cli][fleet]") {
  const std::string cache = hp::test::temp_path("fleet-warm-cache");
  const std::string scenario = kSource + "/data/scenarios/paper_fleet40.json";
  int code = -1;
  hp::test::run_command(kCli + " plan " + scenario + " --cache-dir " + cache, &code);
  REQUIRE(code == 0);
  const std::string json = hp::test::temp_path("fleet-warm-bench.json");
  const std::string log = hp::test::run_command(kBench + " --fleet " + scenario + " --fleet-warm " + cache + " --runs 1 --json " + json, &code);
  INFO(log);
  REQUIRE(code == 0);
  const auto methods = nlohmann::json::parse(hp::test::read_text(json)).at("methods");
  REQUIRE(methods.size() == 3);
  CHECK(methods[0].at("method") == "isolated");
  CHECK(methods[1].at("method") == "ground-delay");
  CHECK(methods[2].at("method") == "fleet, legs stored");
  for (const auto& m : methods) CHECK(m.at("legs_planned") == 0);
  CHECK(methods[2].at("missions_planned") == 40);
  CHECK(methods[2].at("separation_conflicts") == 0);
}

TEST_CASE("hangarbench --cityjson times the import of a file and of a tiled copy of it", "[bench][cli][cityjson]") {
  int code = -1;
  const std::string log = hp::test::run_command(
      kBench + " --cityjson " + kSource + "/tests/fuzz/corpus/cityjson/box.city.json --tiles 9 --runs 2", &code);
  INFO(log);
  REQUIRE(code == 0);
  const auto doc = nlohmann::json::parse(log);
  CHECK(doc.at("as_it_is").at("triangles") == 14);
  CHECK(doc.at("tiled").at("triangles") == 9 * 14);
  CHECK(doc.at("tiled").at("import_s").size() == 2);
  CHECK(doc.at("tiled").at("file_mb").get<double>() > doc.at("as_it_is").at("file_mb").get<double>());
}

TEST_CASE("hangarbench --viewer reports the page's size and its first frame in Chromium", "[bench][cli][html][browser]") {
  const auto chromium = hp::test::chromium_or_skip();
  if (!chromium) return;
  const std::string plan = hp::test::temp_path("bench-viewer-plan.json");
  int code = -1;
  hp::test::run_command(std::string(HANGARPLAN_CLI) + " plan " + kSource + "/data/scenarios/paper.json -o " + plan, &code);
  REQUIRE(code == 0);
  const std::string out = hp::test::run_command(kBench + " --viewer " + plan + " --runs 2", &code);
  INFO(out);
  REQUIRE(code == 0);
  const auto doc = nlohmann::json::parse(out);
  CHECK(doc.at("html_bytes").get<std::size_t>() > 10000);
  CHECK(doc.at("first_frame_ms").size() == 2);
  CHECK(doc.at("first_frame_ms_median").get<double>() > 0.0);
}

TEST_CASE("hangarbench --mesh-scale measures the mosaic size by size, each in a process of its own", "[bench][cli][city][tiles]") {
  const auto data = hp::test::city_or_skip("nyc_midtown_east");
  if (!data) return;
  int code = -1;
  const std::string out = hp::test::run_command("(" + kBench + " --mesh-scale --sizes-km 1,2 --max-memory 1 --warm-runs 3 --data " + *data + "/.. 2>/dev/null)", &code);
  INFO(out);
  REQUIRE(code == 0);
  const auto j = nlohmann::json::parse(out);
  REQUIRE(j.at("sizes").size() == 2);
  const auto& small = j.at("sizes")[0];
  const auto& large = j.at("sizes")[1];
  CHECK(small.at("area_km2") == 1.0);
  CHECK(large.at("area_km2") == 4.0);
  CHECK(large.at("tiles") == 64);
  CHECK(large.at("triangles").get<double>() > 3.0 * small.at("triangles").get<double>());
  CHECK(large.at("octree_nodes").get<double>() > 3.0 * small.at("octree_nodes").get<double>());
  for (const auto& s : j.at("sizes")) {
    CHECK(s.at("missions_planned") == 20);
    CHECK(s.at("cold_build_s").get<double>() > 0.0);
    auto runs = s.at("warm_plan_runs_s").get<std::vector<double>>();
    REQUIRE(runs.size() == 3);
    std::sort(runs.begin(), runs.end());
    CHECK(s.at("warm_plan_20_missions_s").get<double>() == runs[1]);  // the median
    CHECK(s.at("capsule_checks_5m_per_s_in_1km2").get<double>() > 0.0);
    CHECK(s.at("peak_rss_mb").get<double>() >= s.at("cold_peak_rss_mb").get<double>());
    CHECK(s.at("max_memory_gib") == 1.0);
    CHECK(s.at("kept_whole_parts_mb").contains("the voxel indexes"));
    CHECK(s.at("peak_rss_over_budget").get<double>() == Approx(s.at("peak_rss_mb").get<double>() / (1024.0 * 1.048576)));
  }
  CHECK(j.at("growth_per_km2_largest_over_smallest").contains("cold_build_s"));
  // A budget below what 4 km2 keeps whole: that size's run says so, with the budget it needs.
  const std::string refused = hp::test::run_command("(" + kBench + " --mesh-scale --sizes-km 2 --max-memory 0.3 --warm-runs 1 --data " + *data + "/.. 2>/dev/null)", &code);
  INFO(refused);
  REQUIRE(code == 0);
  const auto r = nlohmann::json::parse(refused).at("sizes").at(0);
  CHECK_THAT(r.at("refused").get<std::string>(), Catch::Contains("--max-memory") && Catch::Contains("give --max-memory 0.4"));
}

TEST_CASE("hangarbench --store books the orders in one call, one at a time and by two bookers, and reports it in JSON", "[bench][cli][store]") {
  const std::string json = hp::test::temp_path("store-bench.json");
  int code = -1;
  const std::string log = hp::test::run_command("HANGARPLAN_CACHE_DIR=" + hp::test::temp_path("cache") + " " + kBench + " --store " + kSource +
                                                    "/data/scenarios/paper_fleet40.json --runs 1 --orders 3 --json " + json,
                                                &code);
  INFO(log);
  REQUIRE(code == 0);
  const auto doc = nlohmann::json::parse(hp::test::read_text(json));
  CHECK(doc.at("orders") == 40);
  REQUIRE(doc.at("results").size() == 1);
  const auto& sqlite = doc.at("results")[0];
  CHECK(sqlite.at("backend") == "SQLite");
  CHECK(sqlite.at("orders_in_store") == 37);
  CHECK(sqlite.at("one_order_in_process_s").size() == 3);
  CHECK(sqlite.at("two_bookers_booked") == 40);
  CHECK(sqlite.at("cli_orders_per_s_median").get<double>() > 0.0);
}
