#include "order_booking.h"

#include "hangarplan/data/json_view.h"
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

std::int64_t last_mission(const StoreContents& c) { return c.missions.empty() ? 0 : c.missions.back().seq; }
std::int64_t last_outage(const StoreContents& c) { return c.outages.empty() ? 0 : c.outages.back().seq; }

}  // namespace hp::booking
