#include "hangarplan/planning/fleet_reservations.h"

namespace hp {

FleetReservations::FleetReservations(const std::vector<Hangar>& hangars, const FleetRules& rules)
    : pads(hangars, rules.pad_turnaround_s, rules.time_buffer_s), flights(rules) {}

void FleetReservations::add(const BookedMission& booked) {
  const std::size_t owner = kBookedOwner + booked_ids_.size();
  booked_ids_.push_back(booked.id);
  for (const BookedHold& h : booked.holds) pads.hold(h.hangar, h.pad, h.from_s, h.to_s, owner);
  for (const SegmentMotion& m : booked.flights) flights.add(m);
}

void FleetReservations::rebook(std::size_t owner, const std::string& id) {
  const std::size_t booked = kBookedOwner + booked_ids_.size();
  booked_ids_.push_back(id);
  pads.transfer(owner, booked);
}

}  // namespace hp
