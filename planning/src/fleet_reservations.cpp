#include "hangarplan/planning/fleet_reservations.h"

namespace hp {

FleetReservations::FleetReservations(const std::vector<Hangar>& hangars, const FleetRules& rules)
    : pads(hangars, rules.pad_turnaround_s, rules.time_buffer_s), flights(rules) {}

std::size_t FleetReservations::new_booked_owner(const std::string& id) {
  booked_ids_.push_back(id);
  return kBookedOwner + booked_ids_.size() - 1;
}

void FleetReservations::add(const BookedMission& booked) {
  const std::size_t owner = new_booked_owner(booked.id);
  for (const BookedHold& h : booked.holds) pads.hold(h.hangar, h.pad, h.from_s, h.to_s, owner);
  for (const SegmentMotion& m : booked.flights) flights.add(m);
}

void FleetReservations::rebook(std::size_t owner, const std::string& id) { pads.transfer(owner, new_booked_owner(id)); }

}  // namespace hp
