#include "store_command.h"

#include "hangarplan/data/plan_reader.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/planning/fleet_check.h"
#include "hangarplan/store/booker.h"
#include "hangarplan/store/store_booking.h"

namespace hp {
namespace {

void print(const OrderOutcome& o, std::ostream& out, const char* booked = "booked ") {
  if (o.result == OrderResult::booked)
    out << booked << o.id << ": take-off " << minutes_text(o.takeoff_s) << " from " << o.takeoff_hangar << ", landing " << minutes_text(o.landing_s)
        << " at " << o.landing_hangar << ", delay " << minutes_text(o.delay_s) << " against it alone\n";
  else
    out << "refused " << o.id << ": " << o.reason << "\n";
}

}  // namespace

int run_store_init(const std::string& store, const std::string& scenario, const WorldOptions& world, Diagnostics& diagnostics, std::ostream& out) {
  const StoreInit init = store_init(scenario, world.build(), diagnostics);
  create_store(store, init.header);
  out << "made the store " << store << " for the network of " << scenario;
  if (init.missions_left_out > 0)
    out << "; its " << init.missions_left_out << " mission(s) are not booked (book them with hangarplan book " << store << " ORDERS.json)";
  out << "\n";
  return 0;
}

int run_book(const std::string& store, const std::string& orders, const WorldOptions& world, Diagnostics& diagnostics, std::ostream& out) {
  const auto opened = open_store(store);
  const std::vector<OrderOutcome> outcomes = book_orders(*opened, orders, world.build(), diagnostics);
  std::size_t booked = 0;
  for (const OrderOutcome& o : outcomes) {
    print(o, out);
    booked += o.result == OrderResult::booked;
  }
  out << booked << " of " << outcomes.size() << " orders booked into " << store << "\n";
  return booked == outcomes.size() ? 0 : 1;
}

int run_book_served(const std::string& store, const WorldOptions& world, Diagnostics& diagnostics, std::istream& in, std::ostream& out,
                    std::ostream& err) {
  const auto opened = open_store(store);
  Booker booker(*opened, world.build(), diagnostics);
  out << "ready: " << store << " (one orders document a line; end of input stops)" << std::endl;
  bool refused = false, bad = false;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = "standard input, line " + std::to_string(number);
    try {
      const std::vector<OrderOutcome> outcomes = booker.book(line, where);
      std::size_t booked = 0;
      for (const OrderOutcome& o : outcomes) {
        print(o, out);
        booked += o.result == OrderResult::booked;
      }
      refused = refused || booked < outcomes.size();
      out << "line " << number << ": " << booked << " of " << outcomes.size() << " orders booked" << std::endl;
    } catch (const InputError& e) {
      // A bad document books nothing and the booker takes the next.
      bad = true;
      err << "error: " << e.what() << std::endl;
      out << "line " << number << ": not booked (bad input)" << std::endl;
    }
  }
  return bad ? 2 : refused ? 1 : 0;
}

int run_cancel(const std::string& store, const std::vector<std::string>& ids, std::ostream& out) {
  const auto opened = open_store(store);
  const std::vector<bool> removed = cancel_missions(*opened, ids);
  bool all = true;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    out << (removed[k] ? "cancelled " : "not in the store: ") << ids[k] << "\n";
    all = all && removed[k];
  }
  return all ? 0 : 1;
}

int run_outage(const std::string& store, const OutageOptions& o, const WorldOptions& world, Diagnostics& diagnostics, std::ostream& out) {
  const auto opened = open_store(store);
  const OutageReport report = declare_outage(*opened, {o.hangar, o.from_s, o.to_s, o.now_s}, world.build(), diagnostics);
  out << o.hangar << " is out of service from " << minutes_text(o.from_s) << " to " << minutes_text(o.to_s) << "\n";
  for (const std::string& id : report.not_moved) out << "in the air through " << o.hangar << " (took off by --now-s), not moved: " << id << "\n";
  bool all = true;
  for (const OrderOutcome& r : report.replanned) {
    if (r.result != OrderResult::booked) {
      out << "cancelled " << r.id << ", no route round the outage: " << r.reason << "\n";
      all = false;
    } else {
      print(r, out, "re-planned ");
    }
  }
  out << report.replanned.size() << " mission(s) re-planned round the outage, " << report.not_moved.size() << " in the air\n";
  return all ? 0 : 1;
}

PlanDoc read_plan_or_store(const std::string& where) {
  if (!is_store(where)) return read_plan(where);
  const auto opened = open_store(where);
  return parse_plan(store_plan_json(*opened), where);
}

}  // namespace hp
