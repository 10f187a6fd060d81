#pragma once
// What booking orders into a store takes, shared by the one-call `book` (store_booking.cpp) and the
// booker that stays up (booker.cpp): the orders read and checked, the store's reservations as the
// fleet pass respects them, the ledger that commits each kept mission, the outcomes. Internal to
// hp_store.

#include <cstdint>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include "hangarplan/planning/fleet_ledger.h"
#include "hangarplan/planning/fleet_planner.h"
#include "hangarplan/store/reservation_store.h"
#include "hangarplan/store/store_booking.h"

namespace hp::booking {

using Json = nlohmann::ordered_json;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

Json parse_json(const std::string& text, const std::string& where);
// The scenario of a book call: the store's network with the orders as its missions.
Scenario orders_scenario(const StoreHeader& header, const Json& orders, const std::string& orders_file);
// How many hangars the store's network lists.
std::size_t hangar_count(const StoreHeader& header);
// Every end at a hangar of the store's network (not one placed for the order); else an InputError naming the mission.
void check_ends_in_store(const Scenario& orders, const std::vector<MissionEnds>& ends, std::size_t hangars_in_store);
// Each order's outcome, from the plan of the orders.
std::vector<OrderOutcome> order_outcomes(const FleetPlan& plan, const Scenario& scenario, const std::vector<Hangar>& hangars);
// An orders document ({"missions": [...]}) checked: its list of missions.
const Json& orders_of(const Json& file, const std::string& where);
// The orders whose ids the store has not booked yet; the outcomes of those it has are appended to out.
Json fresh_orders(ReservationStore& store, const Scenario& all, const Json& orders, std::vector<OrderOutcome>& out);

// What a reader has taken from the store: the seqs it has (a read may return some again) and where
// to read on from.
struct SeenRows {
  std::unordered_set<std::int64_t> missions, outages;
  StoreMark mark;
  // The rows of c not seen before, now seen; the mark moved on to c's.
  StoreContents fresh(StoreContents c);
  // What the store gained since the mark that holds a pad or flies from from_s on, as a booking
  // reserves it (not the missions seen already: those are not read again), now seen.
  StoreContents gained(ReservationStore& store, double from_s);
};

// What the store holds, as the fleet pass must respect it.
class BookedReader {
 public:
  BookedReader(const std::vector<Hangar>& hangars, const std::string& store);
  // The store's missions (but those left out) and outages as the pass reserves them.
  std::vector<BookedMission> convert(const StoreContents& c, const std::set<std::string>& left_out = {}) const;
  // A hangar's index by its id; an InputError naming the store if its network has none.
  int hangar(const std::string& id) const;

 private:
  std::string store_;
  std::map<std::string, int> index_;
  std::vector<int> pads_;
};

// The ledger of a book call (or of an outage's re-plan): each mission kept is one transaction, whose
// scope is where the mission's route stands and flies (and its id); a re-plan's is the whole store.
// What it reads and books goes into `seen`.
class StoreLedger final : public FleetLedger {
 public:
  StoreLedger(ReservationStore& store, const BookedReader& reader, const Scenario& scenario, const std::vector<Hangar>& hangars, const Json& orders,
              double window_from_s, SeenRows& seen, bool replan);
  ~StoreLedger() override;

  LedgerLock lock(std::size_t index, const RouteFootprint* route) override;
  bool covers(const RouteFootprint& route) const override;
  void commit(const KeptMission& kept) override;
  void refuse(std::size_t index) override;

 private:
  // The areas the route stands on and flies over (widened by the separation) and the mission's id;
  // the whole store for a re-plan or without a route.
  WriteScope scope_of(std::size_t index, const RouteFootprint* route) const;

  ReservationStore& store_;
  const BookedReader& reader_;
  const Scenario& scenario_;
  const std::vector<Hangar>& hangars_;
  const Json& orders_;
  double from_s_;
  SeenRows& seen_;
  bool replan_;
  bool locked_ = false;
  std::size_t index_ = 0;  // the mission locked for
  WriteScope held_;
};

}  // namespace hp::booking
