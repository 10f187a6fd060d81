#include "hangarplan/store/store_booking.h"

#include <algorithm>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "hangarplan/data/json_view.h"
#include "hangarplan/data/plan_reader.h"
#include "hangarplan/data/plan_writer.h"
#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/planning/fleet_planner.h"
#include "order_booking.h"

namespace hp {
namespace {

using namespace booking;

// The network as the store keeps it: the scenario's hangars listed (ids, places and pads as the
// scenario placed them), so that every later order sees the same hangars whatever its ends.
Json network_scenario(const std::string& scenario_file, const Scenario& scenario, const World& world) {
  Json s = parse_json(read_json_text(scenario_file), scenario_file);
  if (const MeshSpec* mesh = scenario.mesh()) s["world"]["sources"] = mesh->source.files;  // as the reader resolved them: absolute
  Json hangars = Json::array();
  for (const Hangar& h : world.hangars())
    hangars.push_back({{"id", h.id}, {"x_m", h.position_m.x}, {"y_m", h.position_m.y}, {"z_m", h.position_m.z}, {"pads", h.pads}});
  s["hangars"] = hangars;
  s.erase("missions");
  return s;
}

// Plans the orders (the scenario's missions) against the store and commits each one kept. The store
// is read from the earliest release on (less the pad turnaround): nothing before can hold a pad or
// sky the orders need. left_out: missions in the store not to count (those being re-planned).
std::vector<OrderOutcome> plan_into_store(ReservationStore& store, const Scenario& scenario, const Json& orders, const WorldBuildOptions& options,
                                          Diagnostics& diagnostics, const std::string& store_name, std::size_t hangars_in_store,
                                          const std::set<std::string>& left_out) {
  if (scenario.missions.empty()) return {};
  BuiltWorld built = build_world(scenario, options, diagnostics);
  const std::vector<Hangar>& hangars = built.world->hangars();
  check_ends_in_store(scenario, built.mission_ends, hangars_in_store);
  double from_s = kInf;
  for (const MissionSpec& m : scenario.missions) from_s = std::min(from_s, m.release_s);
  from_s -= scenario.fleet.rules.pad_turnaround_s + scenario.fleet.rules.time_buffer_s + 1.0;  // what ends before can hold nothing up
  const BookedReader reader(hangars, store_name);
  SeenRows seen;
  const StoreContents now = seen.fresh(store.read(from_s, kInf, {}, MissionRows::reservations));
  FleetPlanOptions fleet_options;
  fleet_options.legs = {options.cache_dir, &diagnostics};
  fleet_options.booked = reader.convert(now, left_out);
  StoreLedger ledger(store, reader, scenario, hangars, orders, from_s, seen, !left_out.empty());
  fleet_options.ledger = &ledger;
  const FleetPlan plan = plan_fleet(scenario, *built.world, built.mission_ends, fleet_options);
  return order_outcomes(plan, scenario, hangars);
}

}  // namespace

StoreInit store_init(const std::string& scenario_file, const WorldBuildOptions& options, Diagnostics& diagnostics) {
  Scenario scenario = load_scenario(scenario_file);
  StoreInit out;
  out.missions_left_out = scenario.missions.size();
  // The world with the scenario's own missions, so that its hangars are those `plan` places.
  BuiltWorld built = build_world(scenario, options, diagnostics);
  const Json network = network_scenario(scenario_file, scenario, *built.world);
  out.header.scenario_json = network.dump(1);
  // plan.json's network part: the scenario planned with no mission (one dummy end pair is needed to
  // parse it; its result is not kept).
  Json probe = network;
  const Json& hangars = network.at("hangars");
  probe["missions"] = Json::array({{{"id", "store-probe"}, {"start", {{"hangar", hangars.at(0).at("id")}}},
                                    {"goal", {{"hangar", hangars.at(hangars.size() > 1 ? 1 : 0).at("id")}}}}});
  Scenario network_only = parse_scenario(probe.dump(), scenario_file);
  network_only.missions.clear();
  const ScenarioPlanner planner(network_only, *built.world, {});
  const ScenarioPlan empty{std::move(built), {{}, planner.strategy(), planner.energy()}, FleetMode::fleet, {}, {}, {}};
  PlanDoc doc = plan_document(network_only, empty);
  doc.fleet.pads = scenario.hangars.pads;  // the scenario's rule for generated hangars, though the store lists them
  out.header.plan_json = plan_json(doc);
  out.header.epoch_utc = scenario.epoch_utc;
  out.header.pad_turnaround_s = scenario.fleet.rules.pad_turnaround_s;
  out.header.created_by = std::string("hangarplan ") + HANGARPLAN_VERSION;
  return out;
}

std::vector<OrderOutcome> book_orders(ReservationStore& store, const std::string& orders_file, const WorldBuildOptions& options, Diagnostics& diagnostics) {
  const StoreHeader header = store.header();
  const Json file = parse_json(read_json_text(orders_file), orders_file);
  const Json& orders = orders_of(file, orders_file);
  // Parsed whole first: a mistake anywhere in the file books nothing.
  const Scenario all = orders_scenario(header, orders, orders_file);
  std::vector<OrderOutcome> out;
  const Json fresh = fresh_orders(store, all, orders, out);
  if (fresh.empty()) return out;
  const Scenario scenario = orders_scenario(header, fresh, orders_file);
  std::vector<OrderOutcome> planned = plan_into_store(store, scenario, fresh, options, diagnostics, "the store", hangar_count(header), {});
  out.insert(out.end(), planned.begin(), planned.end());
  return out;
}

std::vector<bool> cancel_missions(ReservationStore& store, const std::vector<std::string>& ids) {
  std::vector<bool> out;
  store.begin_write();
  try {
    for (const std::string& id : ids) out.push_back(store.remove(id));
    store.commit();
  } catch (...) {
    store.rollback();
    throw;
  }
  return out;
}

OutageReport declare_outage(ReservationStore& store, const OutageRequest& request, const WorldBuildOptions& options, Diagnostics& diagnostics) {
  const StoreHeader header = store.header();
  const Json network = parse_json(header.scenario_json, "the store's scenario");
  bool known = false;
  for (const Json& h : network.at("hangars")) known = known || h.at("id") == request.hangar;
  if (!known) throw InputError("--hangar", request.hangar, "no such hangar in the store's network");
  if (!(request.to_s >= request.from_s)) throw InputError("--to-s", std::to_string(request.to_s), "the outage must end at or after its start (--from-s)");
  const double turnaround_s = header.pad_turnaround_s;
  // The outage first, in a transaction of its own: from now on no booking lands there.
  store.begin_write();
  store.insert(StoreOutage{0, request.hangar, request.from_s, request.to_s});
  store.commit();
  // The missions that stand on the hangar in the window (a hold [from, to + turnaround) meets it).
  OutageReport report;
  Json orders = Json::array();
  std::set<std::string> moving;
  for (const StoreMission& m : store.read(request.from_s - turnaround_s - 1.0, request.to_s + 1.0).missions) {
    const bool through = std::any_of(m.holds.begin(), m.holds.end(), [&](const StoreHold& h) {
      return h.hangar == request.hangar && h.from_s <= request.to_s + turnaround_s && (!h.to_s || *h.to_s + turnaround_s > request.from_s);
    });
    if (!through) continue;
    if (request.now_s && m.takeoff_s <= *request.now_s) {
      report.not_moved.push_back(m.id);
      continue;
    }
    orders.push_back(parse_json(m.order_json, "the store's order of " + m.id));
    moving.insert(m.id);
  }
  if (orders.empty()) return report;
  const Scenario scenario = orders_scenario(header, orders, "the store's orders");
  report.replanned = plan_into_store(store, scenario, orders, options, diagnostics, "the store", hangar_count(header), moving);
  return report;
}

std::string store_plan_json(ReservationStore& store) {
  const StoreHeader header = store.header();
  Json plan = parse_json(header.plan_json, "the store's plan header");
  const StoreContents c = store.read_all();
  Json missions = Json::array();
  std::vector<PadBooking> bookings;
  double total_delay_s = 0.0;
  for (const StoreMission& m : c.missions) {
    missions.push_back(parse_json(m.plan_json, "the store's plan of " + m.id));
    total_delay_s += missions.back().at("delay_s").get<double>();
    for (const StoreHold& h : m.holds) bookings.push_back({h.hangar, h.pad, m.id, h.from_s, h.to_s});
  }
  std::stable_sort(bookings.begin(), bookings.end(), [](const PadBooking& a, const PadBooking& b) { return a.from_s < b.from_s; });
  plan["missions"] = missions;
  plan["unplanned"] = Json::array();
  Json pads = Json::array();
  for (const PadBooking& b : bookings)
    pads.push_back({{"hangar", b.hangar}, {"pad", b.pad}, {"mission", b.mission}, {"from_s", b.from_s}, {"to_s", b.to_s ? Json(*b.to_s) : Json(nullptr)}});
  plan["pad_bookings"] = pads;
  plan["fleet"]["total_delay_s"] = total_delay_s;
  PlanDoc doc = parse_plan(plan.dump(), "the store");
  doc.fleet.violations = check_fleet(fleet_input(doc)).size();
  return plan_json(doc);
}

}  // namespace hp
