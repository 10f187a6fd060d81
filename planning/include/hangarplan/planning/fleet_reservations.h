#pragma once
// What a fleet pass plans against: the pads' holds and the reserved flights, with whose they are.
// Owners below kBookedOwner are the missions of the pass being planned (their index); from it on,
// what was booked outside the pass (a store's missions and outages, BookedMission), in the order
// added. A FleetSession keeps one between its calls.

#include <cstddef>
#include <string>
#include <vector>

#include "hangarplan/planning/fleet_ledger.h"
#include "hangarplan/planning/flight_index.h"
#include "hangarplan/planning/pad_reservations.h"

namespace hp {

class FleetReservations {
 public:
  static constexpr std::size_t kBookedOwner = std::size_t{1} << 40;

  FleetReservations(const std::vector<Hangar>& hangars, const FleetRules& rules);
  // Its holds and flights reserved, owned by the next booked owner.
  void add(const BookedMission& booked);
  // Its holds, from now on owned by a new booked owner of that name (its flights are reserved already).
  void rebook(std::size_t owner, const std::string& id);
  // The name of a booked owner, for reasons.
  const std::string& booked_id(std::size_t owner) const { return booked_ids_[owner - kBookedOwner]; }

  PadReservations pads;
  FlightIndex flights;

 private:
  std::size_t new_booked_owner(const std::string& id);
  std::vector<std::string> booked_ids_;
};

}  // namespace hp
