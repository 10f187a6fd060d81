#include "check_command.h"

#include <nlohmann/json.hpp>

#include "hangarplan/data/plan_reader.h"
#include "hangarplan/geometry/atomic_file.h"
#include "store_command.h"
#include "hangarplan/planning/fleet_check.h"
#include "table.h"

namespace hp {

namespace {

const char* kind_name(FleetViolation::Kind k) {
  switch (k) {
    case FleetViolation::Kind::no_such_pad: return "no_such_pad";
    case FleetViolation::Kind::pad_double_booked: return "pad_double_booked";
    case FleetViolation::Kind::stay_outside_booking: return "stay_outside_booking";
    case FleetViolation::Kind::separation: return "separation";
  }
  return "";
}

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
      << " m vertically, pads free " << fixed(input.rules.pad_turnaround_s, 0) << " s after a drone leaves\n";
  int pads = 0, stays = 0, separation = 0;
  for (const FleetViolation& v : violations) {
    out << (v.kind == FleetViolation::Kind::separation ? "separation: " : "pad: ") << v.description << "\n";
    separation += v.kind == FleetViolation::Kind::separation;
    stays += v.kind == FleetViolation::Kind::stay_outside_booking;
    pads += v.kind == FleetViolation::Kind::pad_double_booked || v.kind == FleetViolation::Kind::no_such_pad;
  }
  out << violations.size() << " violations: " << pads << " of pad bookings, " << stays << " stops outside a booking, " << separation
      << " of separation\n";
  if (!json_file.empty()) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const FleetViolation& v : violations)
      list.push_back({{"kind", kind_name(v.kind)}, {"missions", v.missions}, {"time_s", v.time_s}, {"horizontal_m", v.horizontal_m},
                      {"vertical_m", v.vertical_m}, {"description", v.description}});
    const nlohmann::ordered_json doc = {{"format", "hangarplan.check/1"},
                                        {"plan", plan_file},
                                        {"planner", plan.fleet.planner},
                                        {"missions", plan.missions.size()},
                                        {"flights", input.flights.size()},
                                        {"segments", segments},
                                        {"pad_bookings", input.bookings.size()},
                                        {"counts", {{"pad", pads}, {"stays_outside_booking", stays}, {"separation", separation}}},
                                        {"violations", list}};
    write_file_atomically(json_file, doc.dump(1) + "\n");
  }
  return violations.empty() ? 0 : 1;
}

}  // namespace hp
