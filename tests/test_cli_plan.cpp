#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include <sys/stat.h>

#include "support/plan_check.h"

using namespace hp;

namespace {

const std::string kCli = HANGARPLAN_CLI;
const std::string kPaper = std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/paper.json";

nlohmann::json plan_paper(const std::string& out, const std::string& extra = "") {
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + kPaper + " -o " + out + " " + extra, &code);
  INFO(log);
  REQUIRE(code == 0);
  return nlohmann::json::parse(test::read_text(out));
}

}  // namespace

TEST_CASE("hangarplan plan on the paper scenario writes a plan that re-checks", "[cli][e2e]") {
  const std::string out = test::temp_path("paper-plan.json");
  const nlohmann::json plan = plan_paper(out);
  CHECK(plan.at("format") == "hangarplan.plan/1");
  REQUIRE(plan.at("missions").size() == 4);
  const auto problems = test::check_grid_plan(plan);
  INFO((problems.empty() ? "" : problems.front()));
  CHECK(problems.empty());

  // Each mission runs from its Table 3 start cell to its goal cell (1-based row, col).
  const int table3[4][4] = {{2, 40, 47, 1}, {1, 5, 49, 49}, {1, 21, 49, 36}, {25, 50, 26, 1}};
  std::map<std::string, nlohmann::json> hangars;
  for (const auto& h : plan.at("hangars")) hangars[h.at("id")] = h;
  for (int k = 0; k < 4; ++k) {
    const auto& m = plan.at("missions")[k];
    const auto& start = hangars.at(m.at("start"));
    const auto& goal = hangars.at(m.at("goal"));
    CHECK(start.at("x_m") == (table3[k][1] - 0.5) * 2000.0);
    CHECK(start.at("y_m") == (table3[k][0] - 0.5) * 2000.0);
    CHECK(goal.at("x_m") == (table3[k][3] - 0.5) * 2000.0);
    CHECK(goal.at("y_m") == (table3[k][2] - 0.5) * 2000.0);
    CHECK(m.at("hangar_sequence").front() == m.at("start"));
    CHECK(m.at("hangar_sequence").back() == m.at("goal"));
    for (const auto& leg : m.at("legs")) CHECK(leg.at("length_m").get<double>() <= 24000.0);
  }
  // Buildings: exactly Table 1's counts, none under a hangar.
  std::map<int, int> counts;
  for (const auto& row : plan.at("world").at("heights_m"))
    for (int h : row) ++counts[h];
  CHECK(counts[30] == 275);
  CHECK(counts[60] == 150);
  CHECK(counts[90] == 50);
  CHECK(counts[120] == 25);
  for (const auto& [id, h] : hangars) {
    const int col = static_cast<int>(h.at("x_m").get<double>() / 2000.0);
    const int row = static_cast<int>(h.at("y_m").get<double>() / 2000.0);
    CHECK(plan.at("world").at("heights_m")[row][col] == 0);
  }
}

TEST_CASE("the paper scenario's layers follow the priorities, one mission per layer", "[cli][e2e][altitude]") {
  const nlohmann::json plan = plan_paper(test::temp_path("paper-layers.json"));
  std::vector<std::pair<double, int>> by_priority;
  for (const auto& m : plan.at("missions")) by_priority.push_back({m.at("priority").at("P"), m.at("layer_m")});
  std::sort(by_priority.rbegin(), by_priority.rend());
  std::vector<int> layers;
  for (auto [p, layer] : by_priority) layers.push_back(layer);
  CHECK(layers == std::vector<int>{120, 90, 60, 30});
}

TEST_CASE("plan with --compare-strategies prints Table 6 per mission with DMCC's reductions", "[cli][e2e][charging]") {
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + kPaper + " --compare-strategies", &code);
  CHECK(code == 0);
  CHECK_THAT(log, Catch::Contains("Charging strategies for mission 3") && Catch::Contains("| CC100 min | DCC min | MCC100 min | DMCC min |") &&
                      Catch::Contains("DMCC charging time vs CC100 -"));
  const std::string plain = test::run_command(kCli + " plan " + kPaper + " --strategy CC100 -o " + test::temp_path("cc100.json"), &code);
  CHECK(code == 0);
  const auto plan = nlohmann::json::parse(test::read_text(test::temp_path("cc100.json")));
  CHECK(plan.at("missions")[0].at("schedule").at("strategy") == "CC100");
  CHECK(test::check_grid_plan(plan).empty());
  test::run_command(kCli + " plan " + kPaper + " --strategy XYZ", &code);
  CHECK(code == 2);
}

TEST_CASE("hangarplan charge prints Table 6 for the paper's legs", "[cli][e2e][charging]") {
  int code = -1;
  const std::string log =
      test::run_command(kCli + " charge --legs-km 9.10,18.91,18.11,18.91,20.02,10.90,17.23,18.11,14.14,12.82", &code);
  CHECK(code == 0);
  CHECK_THAT(log, Catch::Contains("| 2     | 18.91       | 20.3      | 8.6     | 20.3       | 8.6      | 95"));
  CHECK_THAT(log, Catch::Contains("vs CC100 -55.4 %, vs DCC -11.1 %, vs MCC100 -53.7 %"));
  test::run_command(kCli + " charge --legs-km 9,-1", &code);
  CHECK(code == 2);
  test::run_command(kCli + " charge --legs-km 10,23 --reserve-soc 0.1", &code);
  CHECK(code == 1);
}

TEST_CASE("a reserve SOC shortens the usable range and the plan keeps it", "[cli][e2e][charging]") {
  auto doc = nlohmann::json::parse(test::read_text(kPaper));
  doc["charging"]["reserve_soc"] = 0.2;
  doc["missions"][1]["layer_m"] = 60;  // pinned: kept whatever its priority
  const std::string scenario = test::temp_path("reserve.json");
  std::ofstream(scenario) << doc.dump();
  const std::string out = test::temp_path("reserve-plan.json");
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + scenario + " -o " + out, &code);
  INFO(log);
  REQUIRE(code == 0);
  const auto plan = nlohmann::json::parse(test::read_text(out));
  CHECK(test::check_grid_plan(plan).empty());
  CHECK(plan.at("missions")[1].at("layer_m") == 60);
  CHECK(plan.at("missions")[1].at("layer_pinned") == true);
  for (const auto& m : plan.at("missions")) {
    for (const auto& leg : m.at("legs")) CHECK(leg.at("length_m").get<double>() <= 0.8 * 24000.0);
    for (const auto& stop : m.at("schedule").at("stops")) CHECK(stop.at("soc_arrive").get<double>() >= 0.2 - 1e-9);
    CHECK(m.at("schedule").at("soc_at_goal").get<double>() >= 0.2 - 1e-9);
  }
  // The three unpinned missions share the other three layers by priority.
  std::set<int> layers;
  for (const auto& m : plan.at("missions")) layers.insert(m.at("layer_m").get<int>());
  CHECK(layers.size() >= 3);
}

TEST_CASE("an unreachable goal is reported as infeasible, naming the mission, and nothing is written", "[cli][errors]") {
  auto doc = nlohmann::json::parse(test::read_text(kPaper));
  doc["drone"]["charge_range_factor"] = 0.05;  // 1.2 km hops: no hangar reaches another
  const std::string scenario = test::temp_path("unreachable.json");
  std::ofstream(scenario) << doc.dump();
  const std::string out = test::temp_path("unreachable-plan.json");
  std::filesystem::remove(out);
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + scenario + " -o " + out, &code);
  CHECK(code != 0);
  CHECK_FALSE(std::filesystem::exists(out));
  CHECK_THAT(log, Catch::Contains("hangars"));
}

TEST_CASE("the same scenario and seed give a byte-identical plan.json", "[cli][e2e][determinism]") {
  const std::string a = test::temp_path("det-a.json");
  const std::string b = test::temp_path("det-b.json");
  const std::string c = test::temp_path("det-c.json");
  plan_paper(a);
  plan_paper(b);
  plan_paper(c, "--seed 8");
  CHECK(test::read_text(a) == test::read_text(b));
  CHECK(test::read_text(a) != test::read_text(c));
  CHECK(test::check_grid_plan(nlohmann::json::parse(test::read_text(c))).empty());
}

TEST_CASE("a missing scenario file is a usage error naming the file, and writes nothing", "[cli][errors]") {
  const std::string out = test::temp_path("never.json");
  std::filesystem::remove(out);
  int code = -1;
  const std::string log = test::run_command(kCli + " plan /nonexistent/scenario.json -o " + out, &code);
  CHECK(code == 2);
  CHECK_THAT(log, Catch::Contains("/nonexistent/scenario.json") && Catch::Contains("cannot open"));
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("an output that cannot be written has its own exit code, not bad input's", "[cli][errors]") {
  int code = -1;
  // A folder that cannot be made, even by root (missing folders are made: -o out/plan.json just works).
  const std::string log = test::run_command(kCli + " plan " + kPaper + " -o /proc/hangarplan-out/plan.json", &code);
  CHECK(code == 4);
  CHECK_THAT(log, Catch::Contains("cannot make its folder") && Catch::Contains("/proc/hangarplan-out/plan.json"));
  const std::string demo = test::run_command(kCli + " demo --dir /proc/hangarplan-demo", &code);
  CHECK(code == 4);
}

TEST_CASE("check finds the pads the paper's isolated plans share, and no pad with two pads a hangar", "[cli][fleet][check]") {
  const std::string out = test::temp_path("check-paper.json");
  int code = -1;
  std::string log = test::run_command(kCli + " plan " + kPaper + " --isolated -o " + out, &code);
  REQUIRE(code == 0);
  CHECK_THAT(log, Catch::Contains("warning: the missions were planned each as if alone") && Catch::Contains("4 violation"));
  const auto plan = nlohmann::json::parse(test::read_text(out));
  CHECK(plan.at("fleet").at("violations") == 4);
  CHECK(plan.at("fleet").at("planner") == "isolated");
  CHECK(plan.at("epoch_utc") == "2026-01-01T00:00:00Z");
  // Every leg has a time per waypoint; every stop's charge and wait fill the time between legs.
  for (const auto& m : plan.at("missions")) {
    const auto& legs = m.at("legs");
    for (std::size_t k = 0; k < legs.size(); ++k) {
      CHECK(legs[k].at("times_s").size() == legs[k].at("waypoints_m").size());
      if (k == 0) continue;
      const auto& stop = m.at("schedule").at("stops")[k - 1];
      CHECK(legs[k].at("times_s")[0].get<double>() == Approx(stop.at("depart_s").get<double>()));
      CHECK(legs[k - 1].at("times_s").back().get<double>() == Approx(stop.at("arrive_s").get<double>()));
    }
  }
  log = test::run_command(kCli + " check " + out, &code);
  CHECK(code == 1);
  // The double booking the isolated plans make at H22 (missions 4 and 1), listed with its times.
  CHECK_THAT(log, Catch::Contains("pad 0 of H22 is held by missions 4 (89.6 min to 103.7 min") && Catch::Contains("1 (94.7 min to 108.1 min)"));
  // And missions 2 and 4 meet over H27, one landing as the other takes off.
  CHECK_THAT(log, Catch::Contains("separation: missions 2 (H27->H32) and 4 (H22->H27) at 132.5 min: 0.0 m apart horizontally"));
  CHECK_THAT(log, Catch::Contains("4 violations: 3 of pad bookings, 0 stops outside a booking, 1 of separation"));
  // The same as JSON, for tools: the counts, and each violation with its kind, missions and time.
  const std::string check_json = test::temp_path("check-paper.check.json");
  test::run_command(kCli + " check " + out + " --json " + check_json, &code);
  CHECK(code == 1);
  const auto report = nlohmann::json::parse(test::read_text(check_json));
  CHECK(report.at("format") == "hangarplan.check/1");
  CHECK(report.at("planner") == "isolated");
  CHECK(report.at("counts").at("pad") == 3);
  CHECK(report.at("counts").at("separation") == 1);
  REQUIRE(report.at("violations").size() == 4);
  std::multiset<std::string> kinds;
  for (const auto& v : report.at("violations")) kinds.insert(v.at("kind").get<std::string>());
  CHECK(kinds.count("pad_double_booked") == 3);
  CHECK(kinds.count("separation") == 1);
  for (const auto& v : report.at("violations"))
    if (v.at("kind") == "separation") {
      CHECK(v.at("missions") == nlohmann::json::array({"2", "4"}));
      CHECK(v.at("time_s").get<double>() / 60.0 == Approx(132.5).margin(0.05));
      CHECK(v.at("horizontal_m").get<double>() < 30.0);
    }

  // Two pads at every hangar: the same routes, and no pad to report; the two drones over H27 still meet
  // (pads do not part them in the air).
  auto scenario = nlohmann::json::parse(test::read_text(kPaper));
  scenario["hangars"]["pads"] = 2;
  const std::string two = test::temp_path("two-pads.json");
  std::ofstream(two) << scenario.dump();
  const std::string out2 = test::temp_path("check-two-pads.json");
  log = test::run_command(kCli + " plan " + two + " --isolated -o " + out2, &code);
  REQUIRE(code == 0);
  CHECK_THAT(log, Catch::Contains("the fleet check finds 1 violation"));
  log = test::run_command(kCli + " check " + out2, &code);
  INFO(log);
  CHECK(code == 1);
  CHECK_THAT(log, Catch::Contains("1 violations: 0 of pad bookings, 0 stops outside a booking, 1 of separation"));
  const auto plan2 = nlohmann::json::parse(test::read_text(out2));
  CHECK(plan2.at("missions") == plan.at("missions"));
  for (const auto& h : plan2.at("hangars")) CHECK(h.at("pads") == 2);
}

TEST_CASE("a least stop holds every stop that long, alone and in the fleet, and check finds it clean", "[cli][fleet][charging]") {
  auto doc = nlohmann::json::parse(test::read_text(std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/paper_fleet40.json"));
  const double min_stop_s = 1500.0;  // longer than most of its charges, not all
  doc["charging"]["min_stop_s"] = min_stop_s;
  const std::string scenario = test::temp_path("min-stop.json");
  std::ofstream(scenario) << doc.dump();
  for (const char* how : {"", " --isolated"}) {
    INFO(how);
    const std::string out = test::temp_path(std::string("min-stop-plan") + (*how ? "-isolated" : "") + ".json");
    int code = -1;
    const std::string log = test::run_command(kCli + " plan " + scenario + how + " -o " + out, &code);
    INFO(log);
    REQUIRE(code == 0);
    const auto plan = nlohmann::json::parse(test::read_text(out));
    CHECK(plan.at("charging").at("min_stop_s") == min_stop_s);
    int stops = 0, held = 0;
    for (const auto& m : plan.at("missions"))
      for (const auto& stop : m.at("schedule").at("stops")) {
        ++stops;
        const double stood = stop.at("depart_s").get<double>() - stop.at("arrive_s").get<double>();
        CHECK(stood >= min_stop_s - 1e-6);
        CHECK(stood == Approx(stop.at("charge_s").get<double>() + stop.at("wait_s").get<double>()));
        held += stop.at("charge_s").get<double>() < min_stop_s;
      }
    CHECK(stops > 10);
    CHECK(held > 0);  // the rule did something
    if (!*how) {
      CHECK(plan.at("fleet").at("violations") == 0);
      CHECK(plan.at("unplanned").empty());
    }
  }
  doc["charging"]["min_stop_s"] = -1.0;
  std::ofstream(scenario) << doc.dump();
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + scenario + " -o " + test::temp_path("min-stop-bad.json"), &code);
  CHECK(code == 2);
  CHECK_THAT(log, Catch::Contains("charging.min_stop_s"));
}

TEST_CASE("the fleet planner plans the paper scenario and 40 missions on its map with nothing for check to find", "[cli][fleet]") {
  for (const char* name : {"paper.json", "paper_fleet40.json"}) {
    INFO(name);
    const std::string scenario = std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/" + name;
    const std::string out = test::temp_path(std::string("fleet-") + name);
    int code = -1;
    std::string log = test::run_command(kCli + " plan " + scenario + " -o " + out, &code);
    INFO(log);
    REQUIRE(code == 0);
    CHECK(log.find("warning") == std::string::npos);
    const auto plan = nlohmann::json::parse(test::read_text(out));
    CHECK(plan.at("fleet").at("planner") == "fleet");
    CHECK(plan.at("fleet").at("violations") == 0);
    CHECK(plan.at("unplanned").empty());
    double delay = 0.0;
    // (A delay may be negative: a route round a busy stop can arrive before the one planned alone.)
    for (const auto& m : plan.at("missions")) delay += m.at("delay_s").get<double>();
    CHECK(plan.at("fleet").at("total_delay_s").get<double>() == Approx(delay));
    CHECK(test::check_grid_plan(plan).empty());
    log = test::run_command(kCli + " check " + out, &code);
    CHECK(code == 0);
    CHECK_THAT(log, Catch::Contains("0 violations"));
    // The same input, the same bytes.
    const std::string again = test::temp_path(std::string("fleet-again-") + name);
    test::run_command(kCli + " plan " + scenario + " -o " + again, &code);
    CHECK(test::read_text(again) == test::read_text(out));
  }
}

TEST_CASE("a mission that cannot be planned is listed under unplanned while the others are written, and --strict writes nothing", "[cli][fleet]") {
  // Two missions take off from A at once, and A has one pad.
  const nlohmann::json scenario = {
      {"format", "hangarplan.scenario/1"},
      {"world", {{"kind", "grid"}, {"rows", 1}, {"cols", 3}, {"cell_m", 1000.0}, {"heights_m", {{0, 0, 0}}}}},
      {"drone", {{"speed_mps", 10.0}, {"endurance_s", 300.0}}},
      {"hangars", {{{"id", "A"}, {"cell", {1, 1}}}, {{"id", "B"}, {"cell", {1, 2}}}, {{"id", "C"}, {"cell", {1, 3}}}}},
      {"missions", {{{"id", "east"}, {"start", {{"hangar", "A"}}}, {"goal", {{"hangar", "C"}}}},
                    {{"id", "near"}, {"start", {{"hangar", "A"}}}, {"goal", {{"hangar", "B"}}}}}}};
  const std::string path = test::temp_path("one-pad.json");
  std::ofstream(path) << scenario.dump();
  const std::string out = test::temp_path("one-pad-plan.json");
  std::filesystem::remove(out);
  int code = -1;
  std::string log = test::run_command(kCli + " plan " + path + " -o " + out, &code);
  INFO(log);
  CHECK(code == 1);
  CHECK_THAT(log, Catch::Contains("1 of 2 missions not planned") && Catch::Contains("under \"unplanned\""));
  REQUIRE(std::filesystem::exists(out));
  const auto plan = nlohmann::json::parse(test::read_text(out));
  REQUIRE(plan.at("missions").size() == 1);
  REQUIRE(plan.at("unplanned").size() == 1);
  CHECK(plan.at("unplanned")[0].at("id") != plan.at("missions")[0].at("id"));
  CHECK_THAT(plan.at("unplanned")[0].at("reason").get<std::string>(), Catch::Contains("start hangar A"));
  log = test::run_command(kCli + " check " + out, &code);
  CHECK(code == 0);
  std::filesystem::remove(out);
  test::run_command(kCli + " plan " + path + " --strict -o " + out, &code);
  CHECK(code == 1);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("plan -o into a pipe writes into it and leaves the pipe, and -o onto a folder is refused", "[cli][e2e]") {
  // A rename over the path (the atomic write) would have replaced a device such as /dev/null by a file.
  const std::string fifo = test::temp_path("plan.fifo");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  std::string received;
  std::thread reader([&] { received = test::read_text(fifo); });
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + kPaper + " -o " + fifo, &code);
  reader.join();
  INFO(log);
  CHECK(code == 0);
  CHECK(std::filesystem::is_fifo(fifo));
  CHECK(nlohmann::json::parse(received).at("missions").size() == 4);
  const std::string folder = test::temp_path("a-folder");
  std::filesystem::create_directories(folder);
  const std::string refused = test::run_command(kCli + " plan " + kPaper + " -o " + folder, &code);
  CHECK(code == 4);
  CHECK_THAT(refused, Catch::Contains("is a folder"));
  CHECK(std::filesystem::is_directory(folder));
}

TEST_CASE("plan --every-leg plans every leg of the network first, into the store, and writes the same plan", "[cli][e2e][legs]") {
  const std::string cache = test::temp_path("every-leg-cache"), plain_cache = test::temp_path("every-leg-plain");
  int code = -1;
  const std::string plain = test::run_command(kCli + " plan " + kPaper + " -o " + test::temp_path("plain.json") + " --cache-dir " + plain_cache, &code);
  REQUIRE(code == 0);
  const std::string every = test::run_command(kCli + " plan " + kPaper + " -o " + test::temp_path("every.json") + " --every-leg --cache-dir " + cache, &code);
  INFO(every);
  REQUIRE(code == 0);
  CHECK(test::read_text(test::temp_path("every.json")) == test::read_text(test::temp_path("plain.json")));
  const auto planned = [](const std::string& log) {
    const std::size_t at = log.find("legs: ");
    REQUIRE(at != std::string::npos);
    return std::stoi(log.substr(at + 6));
  };
  // The paper's generated hangars at 4 layers, every ordered pair within the range: far more than the
  // 40 legs its missions ask for.
  CHECK(planned(plain) == 40);
  CHECK(planned(every) > 1000);
  // The store then holds them all: a run of the missions alone plans none.
  const std::string warm = test::run_command(kCli + " plan " + kPaper + " -o " + test::temp_path("warm.json") + " --cache-dir " + cache, &code);
  REQUIRE(code == 0);
  CHECK(planned(warm) == 0);
  CHECK(test::read_text(test::temp_path("warm.json")) == test::read_text(test::temp_path("plain.json")));
}
