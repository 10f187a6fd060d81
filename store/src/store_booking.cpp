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

namespace hp {
namespace {

using Json = nlohmann::ordered_json;
constexpr double kInf = std::numeric_limits<double>::infinity();

Json parse_json(const std::string& text, const std::string& where) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    throw InputError(where, "", std::string("not JSON: ") + e.what());
  }
}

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

// The scenario of a book call: the store's network with the orders as its missions.
Scenario orders_scenario(const StoreHeader& header, const Json& orders, const std::string& orders_file) {
  Json s = parse_json(header.scenario_json, "the store's scenario");
  s["missions"] = orders;
  return parse_scenario(s.dump(), orders_file);
}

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
  }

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
};

std::int64_t last_mission(const StoreContents& c) { return c.missions.empty() ? 0 : c.missions.back().seq; }
std::int64_t last_outage(const StoreContents& c) { return c.outages.empty() ? 0 : c.outages.back().seq; }

// Plans the orders (the scenario's missions) against the store and commits each one kept. The store
// is read from the earliest release on (less the pad turnaround): nothing before can hold a pad or
// sky the orders need. left_out: missions in the store not to count (those being re-planned).
std::vector<OrderOutcome> plan_into_store(ReservationStore& store, const Scenario& scenario, const Json& orders, const WorldBuildOptions& options,
                                          Diagnostics& diagnostics, const std::string& store_name, std::size_t hangars_in_store,
                                          const std::set<std::string>& left_out) {
  std::vector<OrderOutcome> out;
  if (scenario.missions.empty()) return out;
  BuiltWorld built = build_world(scenario, options, diagnostics);
  const std::vector<Hangar>& hangars = built.world->hangars();
  if (hangars.size() != hangars_in_store)
    for (std::size_t k = 0; k < scenario.missions.size(); ++k)
      for (int end : {built.mission_ends[k].start, built.mission_ends[k].goal})
        if (static_cast<std::size_t>(end) >= hangars_in_store)
          throw InputError(scenario.missions[k].path, "", "an end of mission " + scenario.missions[k].id +
                                                              " is at no hangar of the store's network (an order flies between its hangars: give {\"hangar\": ID})");
  double from_s = kInf;
  for (const MissionSpec& m : scenario.missions) from_s = std::min(from_s, m.release_s);
  from_s -= scenario.fleet.rules.pad_turnaround_s + scenario.fleet.rules.time_buffer_s + 1.0;  // what ends before can hold nothing up
  const BookedReader reader(hangars, store_name);
  const StoreContents now = store.read(from_s, kInf);
  FleetPlanOptions fleet_options;
  fleet_options.legs = {options.cache_dir, &diagnostics};
  fleet_options.booked = reader.convert(now, left_out);
  StoreLedger ledger(store, reader, scenario, hangars, orders, from_s, last_mission(now), last_outage(now), !left_out.empty());
  fleet_options.ledger = &ledger;
  const FleetPlan plan = plan_fleet(scenario, *built.world, built.mission_ends, fleet_options);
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

std::size_t hangar_count(const StoreHeader& h) {
  const Json s = parse_json(h.scenario_json, "the store's scenario");
  return s.at("hangars").size();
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
  if (!file.is_object()) throw InputError(orders_file, "", "expected an object {\"missions\": [...]}");
  for (const auto& [key, value] : file.items())
    if (key != "missions") throw InputError(orders_file, key, "unknown key (an orders file has \"missions\" only)");
  if (!file.contains("missions") || !file["missions"].is_array() || file["missions"].empty())
    throw InputError(orders_file, "missions", "expected a non-empty list of missions in the scenario's mission form");
  // Parsed whole first: a mistake anywhere in the file books nothing.
  const Scenario all = orders_scenario(header, file["missions"], orders_file);
  std::vector<OrderOutcome> out;
  Json fresh = Json::array();
  for (std::size_t k = 0; k < all.missions.size(); ++k) {
    if (store.contains(all.missions[k].id)) out.push_back({all.missions[k].id, OrderResult::duplicate, 0, 0, 0, {}, {}, "the id \"" + all.missions[k].id + "\" is in the store already"});
    else fresh.push_back(file["missions"][k]);
  }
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
