#include "hangarplan/data/plan_document.h"

namespace hp {

FleetInput fleet_input(const PlanDoc& plan) {
  FleetInput in;
  in.rules = plan.fleet.rules;
  for (const PlanHangarDoc& h : plan.hangars) in.hangar_pads.push_back({h.id, h.pads});
  in.bookings = plan.pad_bookings;
  for (const PlanMissionDoc& m : plan.missions) {
    for (const PlanLegDoc& leg : m.legs) {
      FleetFlight f{m.id, leg.from, leg.to, {}};
      for (std::size_t k = 0; k < leg.waypoints_m.size(); ++k) f.waypoints.push_back({leg.waypoints_m[k], leg.times_s[k]});
      in.flights.push_back(std::move(f));
    }
    if (m.legs.empty()) continue;
    in.stays.push_back({m.id, m.legs.front().from, m.release_s, m.legs.front().times_s.front()});
    for (std::size_t k = 0; k + 1 < m.legs.size(); ++k)
      in.stays.push_back({m.id, m.legs[k].to, m.legs[k].times_s.back(), m.legs[k + 1].times_s.front()});
    const double landed = m.legs.back().times_s.back();
    in.stays.push_back({m.id, m.legs.back().to, landed,
                        plan.fleet.goal_dwell_s ? std::optional<double>(landed + *plan.fleet.goal_dwell_s) : std::nullopt});
  }
  return in;
}

}  // namespace hp
