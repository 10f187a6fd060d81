#include "order_booking.h"

#include <algorithm>
#include <cmath>

#include "hangarplan/data/json_view.h"
#include "hangarplan/data/plan_writer.h"
#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/errors.h"

namespace hp::booking {

Json parse_json(const std::string& text, const std::string& where) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    throw InputError(where, "", std::string("not JSON: ") + e.what());
  }
}

// The scenario of a book call: the store's network with the orders as its missions.
Scenario orders_scenario(const StoreHeader& header, const Json& orders, const std::string& orders_file) {
  Json s = parse_json(header.scenario_json, "the store's scenario");
  s["missions"] = orders;
  return parse_scenario(s.dump(), orders_file);
}

std::size_t hangar_count(const StoreHeader& h) {
  const Json s = parse_json(h.scenario_json, "the store's scenario");
  return s.at("hangars").size();
}


void check_ends_in_store(const Scenario& orders, const std::vector<MissionEnds>& ends, std::size_t hangars_in_store) {
  for (std::size_t k = 0; k < orders.missions.size(); ++k)
    for (int end : {ends[k].start, ends[k].goal})
      if (static_cast<std::size_t>(end) >= hangars_in_store)
        throw InputError(orders.missions[k].path, "", "an end of mission " + orders.missions[k].id +
                                                          " is at no hangar of the store's network (an order flies between its hangars: give {\"hangar\": ID})");
}

// Each order's outcome, from the plan of the orders.
std::vector<OrderOutcome> order_outcomes(const FleetPlan& plan, const Scenario& scenario, const std::vector<Hangar>& hangars) {
  std::vector<OrderOutcome> out;
  for (std::size_t k = 0; k < scenario.missions.size(); ++k) {
    const MissionResult& r = plan.plan.missions[k];
    OrderOutcome o;
    o.id = scenario.missions[k].id;
    if (r.outcome.plan) {
      const TimedMission& t = *plan.timeline.missions[k];
      o.result = OrderResult::booked;
      o.takeoff_s = t.leg_times_s.front().front();
      o.landing_s = t.leg_times_s.back().back();
      o.delay_s = plan.delay_s[k];
      o.takeoff_hangar = hangars[static_cast<std::size_t>(r.outcome.plan->hangar_sequence.front())].id;
      o.landing_hangar = hangars[static_cast<std::size_t>(r.outcome.plan->hangar_sequence.back())].id;
    } else {
      o.reason = r.outcome.failure;
    }
    out.push_back(std::move(o));
  }
  return out;
}

// An orders document ({"missions": [...]}) checked: its list of missions.
const Json& orders_of(const Json& file, const std::string& where) {
  if (!file.is_object()) throw InputError(where, "", "expected an object {\"missions\": [...]}");
  for (const auto& [key, value] : file.items())
    if (key != "missions") throw InputError(where, key, "unknown key (an orders file has \"missions\" only)");
  if (!file.contains("missions") || !file["missions"].is_array() || file["missions"].empty())
    throw InputError(where, "missions", "expected a non-empty list of missions in the scenario's mission form");
  return file["missions"];
}

// The orders whose ids the store has not booked yet, and the outcomes of those it has.
Json fresh_orders(ReservationStore& store, const Scenario& all, const Json& orders, std::vector<OrderOutcome>& out) {
  Json fresh = Json::array();
  for (std::size_t k = 0; k < all.missions.size(); ++k) {
    if (store.contains(all.missions[k].id))
      out.push_back({all.missions[k].id, OrderResult::duplicate, 0, 0, 0, {}, {}, "the id \"" + all.missions[k].id + "\" is in the store already"});
    else
      fresh.push_back(orders[k]);
  }
  return fresh;
}

StoreContents SeenRows::fresh(StoreContents c) {
  std::erase_if(c.missions, [&](const StoreMission& m) { return !missions.insert(m.seq).second; });
  std::erase_if(c.outages, [&](const StoreOutage& o) { return !outages.insert(o.seq).second; });
  mark = c.mark;
  return c;
}

StoreContents SeenRows::gained(ReservationStore& store, double from_s) {
  return fresh(store.read(from_s, kInf, mark, MissionRows::reservations, &missions));
}

BookedReader::BookedReader(const std::vector<Hangar>& hangars, const std::string& store) : store_(store) {
  for (std::size_t k = 0; k < hangars.size(); ++k) index_[hangars[k].id] = static_cast<int>(k);
  pads_.reserve(hangars.size());
  for (const Hangar& h : hangars) pads_.push_back(h.pads);
}

std::vector<BookedMission> BookedReader::convert(const StoreContents& c, const std::set<std::string>& left_out) const {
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

int BookedReader::hangar(const std::string& id) const {
  const auto it = index_.find(id);
  if (it == index_.end()) throw InputError(store_, "", "a reservation names hangar \"" + id + "\", which the store's network does not have");
  return it->second;
}

StoreLedger::StoreLedger(ReservationStore& store, const BookedReader& reader, const Scenario& scenario, const std::vector<Hangar>& hangars,
                         const Json& orders, double window_from_s, SeenRows& seen, bool replan)
    : store_(store), reader_(reader), scenario_(scenario), hangars_(hangars), orders_(orders), from_s_(window_from_s), seen_(seen), replan_(replan) {}

StoreLedger::~StoreLedger() {
  if (locked_) store_.rollback();
}

WriteScope StoreLedger::scope_of(std::size_t index, const RouteFootprint* route) const {
  if (!route || replan_) return {};
  return route_scope(*route, hangars_, scenario_.fleet.rules, scenario_.missions[index].id);
}

bool StoreLedger::covers(const RouteFootprint& route) const { return locked_ && held_.covers(scope_of(index_, &route)); }

LedgerLock StoreLedger::lock(std::size_t index, const RouteFootprint* route) {
  WriteScope scope = scope_of(index, route);
  if (locked_) {
    // Locked again for a route that goes further: what was locked stays in (the pass has read it).
    store_.rollback();
    locked_ = false;
    if (!scope.whole() && !held_.whole()) scope = joined(scope, held_);
  }
  store_.begin_write(scope);
  locked_ = true;
  held_ = std::move(scope);
  index_ = index;
  LedgerLock out;
  out.booked = reader_.convert(seen_.gained(store_, from_s_));
  const std::string& id = scenario_.missions[index].id;
  const bool there = store_.contains(id);
  if (!replan_ && there) out.refusal = "the id \"" + id + "\" was booked meanwhile (by another booker)";
  if (replan_ && !there) out.refusal = "it was cancelled meanwhile";
  return out;
}

void StoreLedger::commit(const KeptMission& kept) {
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
  seen_.missions.insert(store_.insert(m));
  store_.commit();
  locked_ = false;
}

void StoreLedger::refuse(std::size_t index) {
  if (replan_) {
    store_.remove(scenario_.missions[index].id);  // it cannot keep a route through the outage
    store_.commit();
  } else {
    store_.rollback();
  }
  locked_ = false;
}

}  // namespace hp::booking
