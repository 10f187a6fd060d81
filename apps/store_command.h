#pragma once
// The network through the day on a reservation store (store_booking.h): hangarplan store init,
// book, cancel and outage. Exit 0 when everything asked was done, 1 when an order was refused (or an
// id to cancel was not there), 2 on bad input with the store unchanged.

#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "hangarplan/data/plan_document.h"
#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/planning/pipeline.h"
#include "world_options.h"

namespace hp {


int run_store_init(const std::string& store, const std::string& scenario, const WorldOptions& world, Diagnostics& diagnostics, std::ostream& out);
int run_book(const std::string& store, const std::string& orders, const WorldOptions& world, Diagnostics& diagnostics, std::ostream& out);
// book --serve: a booker that stays up (booker.h), one orders document a line of `in` until its end;
// per line the orders' outcomes and a line "line N: B of K orders booked" (flushed). A bad line is
// reported on err and the next one taken. Exit 2 if any line was bad, else 1 if any order was refused.
int run_book_served(const std::string& store, const WorldOptions& world, Diagnostics& diagnostics, std::istream& in, std::ostream& out,
                    std::ostream& err);
int run_cancel(const std::string& store, const std::vector<std::string>& ids, std::ostream& out);

struct OutageOptions {
  std::string hangar;
  double from_s = 0.0, to_s = 0.0;
  std::optional<double> now_s;
};
int run_outage(const std::string& store, const OutageOptions& outage, const WorldOptions& world, Diagnostics& diagnostics, std::ostream& out);

// A plan.json file, or a store read as one (for check and export).
PlanDoc read_plan_or_store(const std::string& where);

}  // namespace hp
