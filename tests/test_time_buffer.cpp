#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "hangarplan/data/plan_document.h"
#include "hangarplan/data/plan_reader.h"
#include "hangarplan/planning/fleet_check.h"
#include "hangarplan/planning/fleet_slack.h"
#include "support/plan_check.h"

// Plans that tolerate being late: fleet.time_buffer_s holds every reservation that much before and
// after its time, and hangarplan check's time slack says how late or early each mission may run.
// Both are checked here by shifting one mission's whole timeline and running the plain check
// (no buffer) on the result.

using namespace hp;

namespace {

const std::string kCli = HANGARPLAN_CLI;
const std::string kFleet40 = std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/paper_fleet40.json";

// The paper's 40-mission fleet planned with that buffer; its plan read back.
PlanDoc plan_fleet40(double buffer_s) {
  auto doc = nlohmann::json::parse(test::read_text(kFleet40));
  doc["fleet"]["time_buffer_s"] = buffer_s;
  const std::string scenario = test::temp_path("buffer-" + std::to_string(static_cast<int>(buffer_s)) + ".json");
  std::ofstream(scenario) << doc.dump();
  const std::string out = test::temp_path("buffer-plan-" + std::to_string(static_cast<int>(buffer_s)) + ".json");
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + scenario + " -o " + out, &code);
  INFO(log);
  REQUIRE(code == 0);
  return read_plan(out);
}

// The plan's timeline with one mission's stays, bookings and flights shifted by delay_s, checked
// without the buffer.
std::size_t violations_with_shift(FleetInput in, const std::string& mission, double delay_s) {
  in.rules.time_buffer_s = 0.0;
  for (FleetFlight& f : in.flights)
    if (f.mission == mission)
      for (TimedWaypoint& w : f.waypoints) w.time_s += delay_s;
  for (PadBooking& b : in.bookings)
    if (b.mission == mission) {
      b.from_s += delay_s;
      if (b.to_s) *b.to_s += delay_s;
    }
  for (PadStay& s : in.stays)
    if (s.mission == mission) {
      s.from_s += delay_s;
      if (s.to_s) *s.to_s += delay_s;
    }
  return check_fleet(in).size();
}

}  // namespace

TEST_CASE("a plan with a time buffer of 30 s stays clean with any one mission 29 s early or late", "[cli][fleet][buffer]") {
  const PlanDoc buffered = plan_fleet40(30.0);
  CHECK(buffered.fleet.rules.time_buffer_s == 30.0);
  const FleetInput in = fleet_input(buffered);
  REQUIRE(in.rules.time_buffer_s == 30.0);
  CHECK(check_fleet(in).empty());
  REQUIRE(buffered.missions.size() == 40);
  for (const PlanMissionDoc& m : buffered.missions)
    for (double shift : {-29.0, -15.0, 15.0, 29.0}) {
      INFO("mission " << m.id << " shifted by " << shift << " s");
      CHECK(violations_with_shift(in, m.id, shift) == 0);
    }
  // The slack check finds agrees: at least the buffer for every mission.
  std::vector<std::string> ids;
  for (const PlanMissionDoc& m : buffered.missions) ids.push_back(m.id);
  for (const MissionSlack& s : mission_slack(in, ids)) {
    CHECK(s.late_s >= 30.0 - 1e-6);
    CHECK(s.early_s >= 30.0 - 1e-6);
  }
  // The same missions without a buffer: some mission 29 s off meets another.
  const FleetInput plain = fleet_input(plan_fleet40(0.0));
  CHECK(check_fleet(plain).empty());
  int broken = 0;
  for (const PlanMissionDoc& m : buffered.missions) broken += violations_with_shift(plain, m.id, 29.0) > 0 || violations_with_shift(plain, m.id, -29.0) > 0;
  CHECK(broken > 0);
}

TEST_CASE("check's time slack is where shifting the mission first breaks the plan, found by brute force", "[cli][fleet][buffer]") {
  const PlanDoc plan = plan_fleet40(0.0);
  const FleetInput in = fleet_input(plan);
  std::vector<std::string> ids;
  for (const PlanMissionDoc& m : plan.missions) ids.push_back(m.id);
  const std::vector<MissionSlack> slack = mission_slack(in, ids);
  int bounded = 0;
  for (std::size_t k = 0; k < 12; ++k) {
    for (const int sign : {1, -1}) {
      const double s = sign > 0 ? slack[k].late_s : slack[k].early_s;
      INFO("mission " << ids[k] << (sign > 0 ? " late " : " early ") << s);
      const double scan_to = std::min(s, 300.0);
      // Clean at every step up to the slack...
      for (double d = 0.0; d < scan_to - 1e-3; d += 0.25) CHECK(violations_with_shift(in, ids[k], sign * d) == 0);
      CHECK(violations_with_shift(in, ids[k], sign * (scan_to - 1e-3)) == 0);
      if (s > 300.0) continue;
      // ... and broken just past it.
      ++bounded;
      bool broken = false;
      for (double past = 1e-4; past <= 1e-2 && !broken; past *= 2.0) broken = violations_with_shift(in, ids[k], sign * (s + past)) > 0;
      CHECK(broken);
    }
  }
  CHECK(bounded >= 12);
}

TEST_CASE("check reports the time buffer a plan promises and breaks, and the slack in --json", "[cli][fleet][buffer]") {
  // A plan made without a buffer, then said to have one of 60 s: check finds where it does not hold.
  const std::string plain = test::temp_path("buffer-plan-0.json");
  (void)plan_fleet40(0.0);
  auto doc = nlohmann::json::parse(test::read_text(plain));
  doc["fleet"]["time_buffer_s"] = 60.0;
  const std::string claimed = test::temp_path("buffer-claimed.json");
  std::ofstream(claimed) << doc.dump();
  const std::string json = test::temp_path("buffer-check.json");
  int code = -1;
  const std::string log = test::run_command(kCli + " check " + claimed + " --json " + json, &code);
  INFO(log);
  CHECK(code == 1);
  CHECK_THAT(log, Catch::Contains("time buffer 60 s"));
  CHECK_THAT(log, Catch::Contains("less than the plan's time buffer of 60 s") || Catch::Contains("within the plan's time buffer of 60 s"));
  const auto result = nlohmann::json::parse(test::read_text(json));
  CHECK(result.at("time_buffer_s") == 60.0);
  CHECK(result.at("counts").at("time_buffer").get<int>() > 0);
  REQUIRE(result.at("slack").size() == 40);
  const double least = result.at("least_slack").at("late_s").get<double>();
  for (const auto& s : result.at("slack"))
    if (!s.at("late_s").is_null()) CHECK(s.at("late_s").get<double>() >= least);
  CHECK(least < 60.0);
}
