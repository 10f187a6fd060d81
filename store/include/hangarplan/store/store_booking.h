#pragma once
// Running a hangar network through the day on a reservation store (reservation_store.h): the store
// made from a scenario, orders booked into it (each planned by the fleet search against everything
// the store holds, fleet_planner.h with a ledger, and committed in a transaction of its own),
// cancelled, hangars taken out of service with the missions through them re-planned, and the store
// read back as a plan.json for check and export.

#include <optional>
#include <string>
#include <vector>

#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/planning/pipeline.h"
#include "hangarplan/store/reservation_store.h"

namespace hp {

// The store's header from a scenario file: the scenario with its missions left out and its mesh
// paths made absolute, and plan.json's network part (the world is built, so its voxel cache is made
// or reused). missions_left_out: how many missions the scenario had (not booked).
struct StoreInit {
  StoreHeader header;
  std::size_t missions_left_out = 0;
};
StoreInit store_init(const std::string& scenario_file, const WorldBuildOptions& options, Diagnostics& diagnostics);

// One order's outcome.
enum class OrderResult { booked, duplicate, refused };
struct OrderOutcome {
  std::string id;
  OrderResult result = OrderResult::refused;
  double takeoff_s = 0.0, landing_s = 0.0, delay_s = 0.0;  // booked
  std::string takeoff_hangar, landing_hangar;
  std::string reason;  // not booked: why, for people
};

// Books the orders of ORDERS.json ({"missions": [...]}, the scenario's mission form) in the fleet's
// order, each against every reservation in the store at the time it is committed.
std::vector<OrderOutcome> book_orders(ReservationStore& store, const std::string& orders_file, const WorldBuildOptions& options,
                                      Diagnostics& diagnostics);

// Frees what the missions hold; per id, whether it was in the store.
std::vector<bool> cancel_missions(ReservationStore& store, const std::vector<std::string>& ids);

struct OutageRequest {
  std::string hangar;
  double from_s = 0.0, to_s = 0.0;
  std::optional<double> now_s;  // missions that took off by then are not moved (default: none has)
};
struct OutageReport {
  std::vector<OrderOutcome> replanned;  // booked again round the outage, or refused (then cancelled)
  std::vector<std::string> not_moved;   // in the air (took off by now) through the hangar in the window
};
OutageReport declare_outage(ReservationStore& store, const OutageRequest& request, const WorldBuildOptions& options, Diagnostics& diagnostics);

// The store as a plan.json text (missions in booking order), for check, export and --format plan.
std::string store_plan_json(ReservationStore& store);

}  // namespace hp
