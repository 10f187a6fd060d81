#include "hangarplan/store/booker.h"

#include <algorithm>
#include <map>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/planning/fleet_planner.h"
#include "order_booking.h"

namespace hp {

using namespace booking;

namespace {

// The store's network as a scenario: its settings and hangars, one mission between its first two
// hangars (a scenario has at least one; it is not planned).
Scenario network_settings(const StoreHeader& header) {
  Json s = parse_json(header.scenario_json, "the store's scenario");
  const Json& hangars = s.at("hangars");
  s["missions"] = Json::array({{{"id", "store-network"}, {"start", {{"hangar", hangars.at(0).at("id")}}},
                                {"goal", {{"hangar", hangars.at(hangars.size() > 1 ? 1 : 0).at("id")}}}}});
  return parse_scenario(s.dump(), "the store's scenario");
}

}  // namespace

struct Booker::State {
  State(ReservationStore& s, const WorldBuildOptions& o, Diagnostics& d)
      : store(s), options(o), diagnostics(d), header(s.header()), settings(network_settings(header)), built(build_world(settings, o, d)),
        hangars_in_store(hangar_count(header)), reader(built.world->hangars(), "the store"),
        session(settings, *built.world, LegStoreOptions{o.cache_dir, &d}) {
    for (std::size_t k = 0; k < built.world->hangars().size(); ++k) hangar_index[built.world->hangars()[k].id] = static_cast<int>(k);
  }

  // What the store gained since the last call, reserved; everything again if a mission went (the
  // store holds fewer than were seen and gained).
  void catch_up() {
    const StoreContents fresh = seen.gained(store, -kInf);
    if (seen.missions.size() == fresh.missions_in_store) {
      take(fresh);
      return;
    }
    session.clear_booked();
    seen = {};
    take(seen.fresh(store.read_all(MissionRows::reservations)));
  }
  void take(const StoreContents& c) {
    for (const BookedMission& b : reader.convert(c)) session.add_booked(b);
  }

  // The orders' ends as hangar indices: by id where every end names one, else placed as `book` does.
  std::vector<MissionEnds> ends_of(const Scenario& orders) const {
    std::vector<MissionEnds> ends;
    for (const MissionSpec& m : orders.missions) {
      const auto a = m.start.hangar ? hangar_index.find(*m.start.hangar) : hangar_index.end();
      const auto b = m.goal.hangar ? hangar_index.find(*m.goal.hangar) : hangar_index.end();
      if (a == hangar_index.end() || b == hangar_index.end()) {
        BuiltWorld placed = build_world(orders, options, diagnostics);
        check_ends_in_store(orders, placed.mission_ends, hangars_in_store);
        return placed.mission_ends;
      }
      ends.push_back({a->second, b->second});
    }
    return ends;
  }

  ReservationStore& store;
  WorldBuildOptions options;
  Diagnostics& diagnostics;
  StoreHeader header;
  Scenario settings;
  BuiltWorld built;
  std::size_t hangars_in_store;
  BookedReader reader;
  FleetSession session;
  std::map<std::string, int> hangar_index;
  SeenRows seen;
};

Booker::Booker(ReservationStore& store, const WorldBuildOptions& options, Diagnostics& diagnostics)
    : state_(std::make_unique<State>(store, options, diagnostics)) {
  state_->take(state_->seen.fresh(store.read_all(MissionRows::reservations)));
}

Booker::~Booker() = default;

std::vector<OrderOutcome> Booker::book(const std::string& orders_text, const std::string& where) {
  State& s = *state_;
  const Json file = parse_json(orders_text, where);
  const Json& orders = orders_of(file, where);
  // Parsed whole first: a mistake anywhere in the document books nothing.
  const Scenario all = orders_scenario(s.header, orders, where);
  std::vector<OrderOutcome> out;
  const Json fresh = fresh_orders(s.store, all, orders, out);
  if (fresh.empty()) return out;
  const Scenario scenario = orders_scenario(s.header, fresh, where);
  const std::vector<MissionEnds> ends = s.ends_of(scenario);
  s.catch_up();
  StoreLedger ledger(s.store, s.reader, scenario, s.built.world->hangars(), fresh, -kInf, s.seen, false);
  FleetPlanOptions options;
  options.ledger = &ledger;
  const FleetPlan plan = s.session.plan(scenario, ends, options);
  std::vector<OrderOutcome> planned = order_outcomes(plan, scenario, s.built.world->hangars());
  out.insert(out.end(), planned.begin(), planned.end());
  return out;
}

}  // namespace hp
