#include "check_command.h"

#include "hangarplan/data/plan_reader.h"
#include "store_command.h"
#include "hangarplan/planning/fleet_check.h"
#include "table.h"

namespace hp {

int run_check_command(const std::string& plan_file, std::ostream& out) {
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
  return violations.empty() ? 0 : 1;
}

}  // namespace hp
