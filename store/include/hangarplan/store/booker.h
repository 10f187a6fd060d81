#pragma once
// A booker that stays up between orders (`hangarplan book STORE --serve`): the store's network, its
// world and legs, and what the store holds are loaded once and kept (a FleetSession, fleet_planner.h).
// Each call reads only what the store gained since the call before (all of it again if a mission
// was removed meanwhile: a cancel, an outage's re-plan), plans the orders against it with the fleet
// search, and commits each kept one in a transaction of its own, re-reading under the write lock
// what other bookers committed meanwhile, as `book` does (store_booking.h). Orders whose ends name
// the store's hangars by id are booked without building anything; other ends are placed as `book`
// places them (the world built again for that call).
//
// Threads: one Booker per thread and store (as a ReservationStore); several processes may book
// into one store at once.

#include <memory>
#include <string>
#include <vector>

#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/planning/pipeline.h"
#include "hangarplan/store/reservation_store.h"
#include "hangarplan/store/store_booking.h"

namespace hp {

class Booker {
 public:
  Booker(ReservationStore& store, const WorldBuildOptions& options, Diagnostics& diagnostics);
  ~Booker();
  Booker(const Booker&) = delete;
  Booker& operator=(const Booker&) = delete;

  // The orders of an orders document ({"missions": [...]}, the scenario's mission form; `where`
  // names it in errors), as book_orders books them: duplicates refused, a mistake anywhere books
  // nothing (InputError).
  std::vector<OrderOutcome> book(const std::string& orders_text, const std::string& where);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hp
