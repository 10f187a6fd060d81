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
#include <vector>

#include "hangarplan/data/plan_writer.h"
#include "hangarplan/geometry/errors.h"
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
std::int64_t last_mission(const StoreContents& c);
std::int64_t last_outage(const StoreContents& c);

// What the store holds, as the fleet pass must respect it.
class BookedReader {
 public:
  BookedReader(const std::vector<Hangar>& hangars, const std::string& store) : store_(store) {
    for (std::size_t k = 0; k < hangars.size(); ++k) index_[hangars[k].id] = static_cast<int>(k);
    pads_.reserve(hangars.size());
    for (const Hangar& h : hangars) pads_.push_back(h.pads);
  }
  std::vector<BookedMission> convert(const StoreContents& c, const std::set<std::string>& left_out = {}) const {
    std::vector<BookedMission> out;
    for (const StoreMission& m : c.missions) {
      if (left_out.count(m.id)) continue;
      BookedMission b{m.id, {}, m.flights};
      for (const StoreHold& h : m.holds) b.holds.push_back({hangar(h.hangar), h.pad, h.from_s, h.to_s});
      out.push_back(std::move(b));
    }
    for (const StoreOutage& o : c.outages) {
      BookedMission b{"the outage of " + o.hangar + " (" + minutes_text(o.from_s) + " to " + minutes_text(o.to_s) + ")", {}, {}};
      const int h = hangar(o.hangar);
      for (int pad = 0; pad < pads_[static_cast<std::size_t>(h)]; ++pad) b.holds.push_back({h, pad, o.from_s, o.to_s});
      out.push_back(std::move(b));
    }
    return out;
  }
  int hangar(const std::string& id) const {
    const auto it = index_.find(id);
    if (it == index_.end()) throw InputError(store_, "", "a reservation names hangar \"" + id + "\", which the store's network does not have");
    return it->second;
  }

 private:
  std::string store_;
  std::map<std::string, int> index_;
  std::vector<int> pads_;
};

// The ledger of a book call (or of an outage's re-plan): each mission kept is one transaction.
class StoreLedger final : public FleetLedger {
 public:
  StoreLedger(ReservationStore& store, const BookedReader& reader, const Scenario& scenario, const std::vector<Hangar>& hangars, const Json& orders,
              double window_from_s, std::int64_t seen_missions, std::int64_t seen_outages, bool replan)
      : store_(store),
        reader_(reader),
        scenario_(scenario),
        hangars_(hangars),
        orders_(orders),
        from_s_(window_from_s),
        seen_missions_(seen_missions),
        seen_outages_(seen_outages),
        replan_(replan) {}
  ~StoreLedger() override {
    if (locked_) store_.rollback();
  }

  LedgerLock lock(std::size_t index) override {
    store_.begin_write();
    locked_ = true;
    LedgerLock out;
    const StoreContents changed = store_.read(from_s_, kInf, seen_missions_, seen_outages_);
    for (const StoreMission& m : changed.missions) seen_missions_ = std::max(seen_missions_, m.seq);
    for (const StoreOutage& o : changed.outages) seen_outages_ = std::max(seen_outages_, o.seq);
    missions_read_ += changed.missions.size();
    out.booked = reader_.convert(changed);
    const std::string& id = scenario_.missions[index].id;
    const bool there = store_.contains(id);
    if (!replan_ && there) out.refusal = "the id \"" + id + "\" was booked meanwhile (by another booker)";
    if (replan_ && !there) out.refusal = "it was cancelled meanwhile";
    return out;
  }

  void commit(const KeptMission& kept) override {
    const MissionSpec& spec = scenario_.missions[kept.index];
    StoreMission m;
    m.id = spec.id;
    m.order_json = orders_[kept.index].dump();
    m.plan_json = mission_json_text(mission_document(kept.result, kept.timed, spec.release_s, kept.delay_s, hangars_));
    m.takeoff_s = kept.timed.leg_times_s.front().front();
    for (const PadBooking& b : kept.bookings) m.holds.push_back({b.hangar, b.pad, b.from_s, b.to_s});
    any_flight_segment(kept.result.outcome.plan->legs, kept.timed, [&](const SegmentMotion& f) {
      m.flights.push_back(f);
      return false;
    });
    if (replan_) store_.remove(spec.id);
    seen_missions_ = store_.insert(m);
    store_.commit();
    locked_ = false;
    ++missions_read_;
  }

  // The highest seqs seen, and how many missions it read or wrote (what others booked meanwhile, and its own).
  std::int64_t seen_missions() const { return seen_missions_; }
  std::int64_t seen_outages() const { return seen_outages_; }
  std::size_t missions_read() const { return missions_read_; }

  void refuse(std::size_t index) override {
    if (replan_) {
      store_.remove(scenario_.missions[index].id);  // it cannot keep a route through the outage
      store_.commit();
    } else {
      store_.rollback();
    }
    locked_ = false;
  }

 private:
  ReservationStore& store_;
  const BookedReader& reader_;
  const Scenario& scenario_;
  const std::vector<Hangar>& hangars_;
  const Json& orders_;
  double from_s_;
  std::int64_t seen_missions_, seen_outages_;
  bool replan_;
  bool locked_ = false;
  std::size_t missions_read_ = 0;
};

}  // namespace hp::booking
