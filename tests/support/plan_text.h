#pragma once
// A fleet plan as text, for tests that compare plans to the bit.

#include <sstream>
#include <string>

#include "hangarplan/planning/fleet_planner.h"

namespace hp::test {

// A plan as text, every number to the bit: routes, legs, times, waits and bookings.
inline std::string plan_text(const FleetPlan& p) {
  std::ostringstream out;
  out << std::hexfloat;
  for (std::size_t k = 0; k < p.plan.missions.size(); ++k) {
    const MissionResult& m = p.plan.missions[k];
    out << k << ": " << (m.outcome.plan ? "" : m.outcome.failure) << "\n";
    if (!m.outcome.plan) continue;
    for (int h : m.outcome.plan->hangar_sequence) out << h << " ";
    for (const PlannedLeg& leg : m.outcome.plan->legs)
      for (const Vec3& w : leg.waypoints_m) out << w.x << "," << w.y << "," << w.z << " ";
    const TimedMission& t = *p.timeline.missions[k];
    out << "\n" << t.start_wait_s << " ";
    for (const auto& times : t.leg_times_s)
      for (double x : times) out << x << " ";
    for (double w : t.wait_s) out << w << " ";
    out << p.delay_s[k] << "\n";
  }
  for (const PadBooking& b : p.timeline.bookings) out << b.hangar << " " << b.pad << " " << b.mission << " " << b.from_s << " " << b.to_s.value_or(-1.0) << "\n";
  return out.str();
}

}  // namespace hp::test
