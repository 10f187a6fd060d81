#include "check_command.h"

#include <algorithm>
#include <limits>

#include <nlohmann/json.hpp>

#include "hangarplan/data/plan_reader.h"
#include "hangarplan/geometry/atomic_file.h"
#include "store_command.h"
#include "hangarplan/planning/fleet_check.h"
#include "hangarplan/planning/fleet_slack.h"
#include "table.h"

namespace hp {

namespace {

std::string slack_text(double s) { return s == std::numeric_limits<double>::infinity() ? "> " + fixed(kSlackHorizon_s / 60.0, 0) + " min" : fixed(s, 1) + " s"; }
nlohmann::ordered_json slack_json(double s) { return s == std::numeric_limits<double>::infinity() ? nlohmann::ordered_json() : nlohmann::ordered_json(s); }

}  // namespace

int run_check_command(const std::string& plan_file, std::ostream& out, const std::string& json_file) {
  const PlanDoc plan = read_plan_or_store(plan_file);
  const FleetInput input = fleet_input(plan);
  const std::vector<FleetViolation> violations = check_fleet(input);
  std::size_t segments = 0;
  for (const FleetFlight& f : input.flights) segments += f.waypoints.size() - 1;
  out << plan_file << ": " << plan.missions.size() << " missions (planned " << plan.fleet.planner << "), " << input.flights.size()
      << " flights of " << segments << " segments, " << input.bookings.size() << " pad bookings; separation "
      << fixed(input.rules.separation_m, 1) << " m horizontally while within " << fixed(input.rules.vertical_separation_m, 1)
      << " m vertically, pads free " << fixed(input.rules.pad_turnaround_s, 0) << " s after a drone leaves, time buffer "
      << fixed(input.rules.time_buffer_s, 0) << " s\n";
  int pads = 0, stays = 0, separation = 0, buffer = 0;
  for (const FleetViolation& v : violations) {
    out << (v.kind == FleetViolation::Kind::separation ? "separation: " : v.kind == FleetViolation::Kind::time_buffer ? "time buffer: " : "pad: ")
        << v.description << "\n";
    separation += v.kind == FleetViolation::Kind::separation;
    stays += v.kind == FleetViolation::Kind::stay_outside_booking;
    pads += v.kind == FleetViolation::Kind::pad_double_booked || v.kind == FleetViolation::Kind::no_such_pad;
    buffer += v.kind == FleetViolation::Kind::time_buffer;
  }
  out << violations.size() << " violations: " << pads << " of pad bookings, " << stays << " stops outside a booking, " << separation
      << " of separation, " << buffer << " of the time buffer\n";

  std::vector<std::string> ids;
  for (const PlanMissionDoc& m : plan.missions) ids.push_back(m.id);
  const std::vector<MissionSlack> slack = mission_slack(input, ids);
  const auto late = std::min_element(slack.begin(), slack.end(), [](const MissionSlack& a, const MissionSlack& b) { return a.late_s < b.late_s; });
  const auto early = std::min_element(slack.begin(), slack.end(), [](const MissionSlack& a, const MissionSlack& b) { return a.early_s < b.early_s; });
  if (!slack.empty()) {
    Table table({"mission", "may run late", "against", "may run early", "against"});
    for (const MissionSlack& s : slack) table.add_row({s.mission, slack_text(s.late_s), s.late_against, slack_text(s.early_s), s.early_against});
    out << "time slack: how late or early each mission may run, all else as planned, before it meets another on a pad or in the air\n"
        << table.markdown() << "least slack: " << slack_text(late->late_s) << " late (mission " << late->mission << "), "
        << slack_text(early->early_s) << " early (mission " << early->mission << ")\n";
  }
  if (!json_file.empty()) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const FleetViolation& v : violations)
      list.push_back({{"kind", violation_kind_name(v.kind)}, {"missions", v.missions}, {"time_s", v.time_s}, {"horizontal_m", v.horizontal_m},
                      {"vertical_m", v.vertical_m}, {"description", v.description}});
    nlohmann::ordered_json slack_list = nlohmann::ordered_json::array();
    for (const MissionSlack& s : slack)
      slack_list.push_back({{"mission", s.mission}, {"late_s", slack_json(s.late_s)}, {"late_against", s.late_against},
                            {"early_s", slack_json(s.early_s)}, {"early_against", s.early_against}});
    const nlohmann::ordered_json doc = {{"format", "hangarplan.check/1"},
                                        {"plan", plan_file},
                                        {"planner", plan.fleet.planner},
                                        {"missions", plan.missions.size()},
                                        {"flights", input.flights.size()},
                                        {"segments", segments},
                                        {"pad_bookings", input.bookings.size()},
                                        {"time_buffer_s", input.rules.time_buffer_s},
                                        {"counts", {{"pad", pads}, {"stays_outside_booking", stays}, {"separation", separation}, {"time_buffer", buffer}}},
                                        {"violations", list},
                                        {"slack_horizon_s", kSlackHorizon_s},
                                        {"least_slack", {{"late_s", slack.empty() ? nlohmann::ordered_json() : slack_json(late->late_s)},
                                                         {"early_s", slack.empty() ? nlohmann::ordered_json() : slack_json(early->early_s)}}},
                                        {"slack", slack_list}};
    write_file_atomically(json_file, doc.dump(1) + "\n");
  }
  return violations.empty() ? 0 : 1;
}

}  // namespace hp
