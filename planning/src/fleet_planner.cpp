#include "hangarplan/planning/fleet_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "hangarplan/planning/fleet_search.h"
#include "hangarplan/planning/flight_index.h"
#include "hangarplan/planning/pad_reservations.h"

namespace hp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// What a pass holds: the pads and the flights of the missions inserted so far.
struct Reserved {
  Reserved(const std::vector<Hangar>& hangars, const FleetRules& rules) : pads(hangars, rules.pad_turnaround_s), flights(rules) {}
  PadReservations pads;
  FlightIndex flights;
};

// A mission inserted: its route, schedule and timeline, with the holds and flights to reserve.
struct Inserted {
  MissionResult result;
  TimedMission timed;
  std::vector<PadBooking> bookings;
  std::vector<int> booking_hangars;  // per booking, the hangar's index
};

// The route the search found as the plan's types: legs, the schedule with its waits, the pads held.
std::optional<Inserted> insert_route(const TimedRoute& route, const MissionSpec& m, int layer_m, const std::vector<Hangar>& hangars,
                                     const FleetSearchConfig& config) {
  Inserted in;
  MissionPlan plan{m.id, layer_m, route.hangars, 0.0, {}, 0};
  std::vector<double> lengths;
  for (const PlannedLeg* leg : route.legs) {
    plan.legs.push_back(*leg);
    plan.coarse_length_m += distance(hangars[static_cast<std::size_t>(leg->from)].xy(), hangars[static_cast<std::size_t>(leg->to)].xy());
    lengths.push_back(leg->length_m);
  }
  Schedule schedule = schedule_mission(lengths, m.release_s, config.energy, config.strategy);
  if (!schedule.feasible()) return std::nullopt;  // the search charged otherwise: a bug, reported by the caller
  const std::size_t n = route.legs.size();
  in.timed.start_wait_s = route.depart_s.front() - m.release_s;
  for (std::size_t leg = 0; leg < n; ++leg) in.timed.leg_times_s.push_back(waypoint_times_s(plan.legs[leg].waypoints_m, route.depart_s[leg], config.speed_mps));
  for (std::size_t s = 0; s + 1 < n; ++s) {
    ScheduleStop& stop = schedule.stops[s];
    stop.arrive_s = route.arrive_s[s];
    stop.depart_s = route.depart_s[s + 1];
    in.timed.wait_s.push_back(stop.depart_s - (stop.arrive_s + stop.charge_s));  // as the search summed it: never below 0
  }
  schedule.arrive_goal_s = route.arrive_s.back();
  schedule.total_s = schedule.arrive_goal_s - schedule.release_s;
  auto book = [&](std::size_t k, double from, std::optional<double> to) {
    in.bookings.push_back({hangars[static_cast<std::size_t>(route.hangars[k])].id, route.pads[k], m.id, from, to});
    in.booking_hangars.push_back(route.hangars[k]);
  };
  book(0, m.release_s, route.depart_s.front());
  for (std::size_t s = 1; s < n; ++s) book(s, route.arrive_s[s - 1], route.depart_s[s]);
  book(n, route.arrive_s.back(), config.goal_dwell_s ? std::optional<double>(route.arrive_s.back() + *config.goal_dwell_s) : std::nullopt);
  for (PlannedLeg& leg : plan.legs) leg.within_range = leg.length_m <= config.energy.max_leg_m();
  in.result.outcome.plan = std::move(plan);
  in.result.schedule = std::move(schedule);
  return in;
}

void reserve(Reserved& reserved, std::size_t owner, const Inserted& in) {
  reserved.pads.release(owner);
  for (std::size_t b = 0; b < in.bookings.size(); ++b)
    reserved.pads.hold(in.booking_hangars[b], in.bookings[b].pad, in.bookings[b].from_s, in.bookings[b].to_s, owner);
  const MissionPlan& m = *in.result.outcome.plan;
  for (std::size_t leg = 0; leg < m.legs.size(); ++leg)
    for (std::size_t i = 0; i + 1 < m.legs[leg].waypoints_m.size(); ++i)
      reserved.flights.add({m.legs[leg].waypoints_m[i], m.legs[leg].waypoints_m[i + 1], in.timed.leg_times_s[leg][i], in.timed.leg_times_s[leg][i + 1]});
}

std::string names_of(const std::vector<std::size_t>& owners, const Scenario& s) {
  std::string out;
  for (std::size_t k = 0; k < owners.size() && k < 5; ++k) out += (k ? ", " : "") + s.missions[owners[k]].id;
  if (owners.size() > 5) out += " and " + std::to_string(owners.size() - 5) + " more";
  return out;
}

// The ground-delay baseline: the route alone, its whole wait at the start, until every stay has a
// free pad and every leg a clear sky.
std::optional<Inserted> ground_delay_fit(std::size_t owner, const MissionResult& alone, const MissionSpec& spec, const Reserved& reserved,
                                         const std::vector<Hangar>& hangars, const FleetSearchConfig& config, double deadline_s) {
  const MissionPlan& m = *alone.outcome.plan;
  const Schedule& s = *alone.schedule;
  double wait = 0.0;
  for (int round = 0; round < 100000; ++round) {
    std::vector<double> waits(m.legs.size(), 0.0);
    waits[0] = wait;
    const RouteTiming timing = time_route(m, s, waits, hangars, config.speed_mps, config.goal_dwell_s);
    if (timing.stays.back().from_s > deadline_s) return std::nullopt;
    double later = 0.0;
    TimedRoute route{m.hangar_sequence, {}, {}, {}, {}};
    for (std::size_t k = 0; k < timing.stays.size() && later == 0.0; ++k) {
      const PadStay& stay = timing.stays[k];
      const int hangar = m.hangar_sequence[k];
      const auto pad = reserved.pads.free_pad(hangar, stay.from_s, stay.to_s, owner);
      if (!pad) {
        if (k == 0) return std::nullopt;  // the start pad is not free from the release: waiting cannot help
        const double free = reserved.pads.free_again_s(hangar, stay.from_s, stay.to_s ? std::optional<double>(*stay.to_s - stay.from_s) : std::nullopt, owner);
        if (free == kInf) return std::nullopt;
        later = std::max(1e-3, free - stay.from_s);
        break;
      }
      route.pads.push_back(*pad);
      if (k >= m.legs.size()) break;
      const double depart = timing.leg_times_s[k].front();
      const auto clear = clear_departure(m.legs[k], depart, kInf, reserved.flights, config);
      if (!clear) return std::nullopt;
      later = *clear - depart;
      route.legs.push_back(&m.legs[k]);
      route.depart_s.push_back(depart);
      route.arrive_s.push_back(timing.leg_times_s[k].back());
    }
    if (later == 0.0) {
      std::optional<Inserted> in = insert_route(route, spec, m.layer_m, hangars, config);
      if (in) in->result.outcome.plan->replans = m.replans;
      return in;
    }
    wait += later;
  }
  return std::nullopt;
}

struct PassResult {
  FleetPlan plan;
  std::vector<bool> repairable;  // unplanned for want of room (not for want of a route, nor for a goal another drone parks on)
};

// One pass: every mission inserted in `order` against those before it.
PassResult fleet_pass(const Scenario& scenario, const FleetConfig& fleet, const std::vector<Hangar>& hangars,
                      const std::vector<MissionEnds>& ends, ScenarioPlanner& planner, const MissionsPlan& isolated,
                      const std::vector<std::size_t>& order, const FleetSearchConfig& search, const FleetPlanOptions& options) {
  const std::size_t n = scenario.missions.size();
  PassResult out{{isolated, {std::vector<std::optional<TimedMission>>(n), {}}, std::vector<double>(n, 0.0), std::vector<FleetFailure>(n, FleetFailure::none), {}},
                 std::vector<bool>(n, false)};
  Reserved reserved(hangars, fleet.rules);
  // Every start pad held at the release, in the order, so that no mission plans a stop onto a pad
  // another drone starts from. Drones that park at their goal to the end hold its pad from the
  // earliest they could land there (the straight flight from the release), so that no mission before
  // them in the order plans a stop onto a pad a drone will come to rest on.
  auto hold_start = [&](std::size_t k) {
    const double release = scenario.missions[k].release_s;
    if (const auto pad = reserved.pads.free_pad(ends[k].start, release, release, k)) reserved.pads.hold(ends[k].start, *pad, release, release, k);
  };
  auto hold_goal = [&](std::size_t k) {
    const double straight = distance(hangars[static_cast<std::size_t>(ends[k].start)].xy(), hangars[static_cast<std::size_t>(ends[k].goal)].xy());
    const double from = scenario.missions[k].release_s + straight / search.speed_mps;
    if (const auto pad = reserved.pads.free_pad(ends[k].goal, from, std::nullopt, k)) reserved.pads.hold(ends[k].goal, *pad, from, std::nullopt, k);
  };
  for (std::size_t k : order)
    if (isolated.missions[k].coarse_sequence) hold_start(k);
  if (!fleet.goal_dwell_s)
    for (std::size_t k : order)
      if (isolated.missions[k].coarse_sequence) hold_goal(k);
  std::map<int, LayerNetwork> networks;
  for (std::size_t k : order) {
    const MissionResult& alone = isolated.missions[k];
    MissionResult& result = out.plan.plan.missions[k];
    if (!alone.coarse_sequence) {
      out.plan.failure[k] = FleetFailure::no_route;
      continue;  // unreachable: its failure stands
    }
    const MissionSpec& spec = scenario.missions[k];
    const double straight = distance(hangars[static_cast<std::size_t>(ends[k].start)].xy(), hangars[static_cast<std::size_t>(ends[k].goal)].xy());
    // The latest arrival: max_delay_s after its arrival alone (or, unplanned alone, after a generous bound).
    const double deadline = (alone.schedule ? alone.schedule->arrive_goal_s : spec.release_s + 3.0 * straight / search.speed_mps + 3600.0) + options.max_delay_s;
    std::vector<std::string> tried;
    std::optional<FleetFailure> first_failure;
    std::optional<Inserted> placed;
    bool shared_goal = false;
    const std::vector<int> layers =
        options.ground_delay ? std::vector<int>{alone.outcome.plan ? alone.outcome.plan->layer_m : alone.assigned_layer_m} : layers_to_try(fleet.layers_m, alone.assigned_layer_m, alone.layer_pinned);
    for (int layer : layers) {
      const std::string at = std::to_string(layer) + " m: ";
      if (options.ground_delay) {
        if (alone.outcome.plan) placed = ground_delay_fit(k, alone, spec, reserved, hangars, search, deadline);
        if (placed) break;
        tried.push_back(at + (alone.outcome.plan ? "no start within a delay of " + minutes_text(options.max_delay_s) : alone.outcome.failure));
        first_failure = first_failure.value_or(alone.outcome.plan ? FleetFailure::too_late : FleetFailure::no_route);
        continue;
      }
      auto network = networks.find(layer);
      if (network == networks.end()) network = networks.emplace(layer, LayerNetwork(planner.mission_planner().layer_graph(layer), search)).first;
      const SearchResult found = earliest_route({k, ends[k].start, ends[k].goal, layer, spec.release_s, deadline}, network->second,
                                                planner.legs(), reserved.pads, reserved.flights, search);
      out.plan.stats.expansions += found.expansions;
      if (found.route) {
        placed = insert_route(*found.route, spec, layer, hangars, search);
        if (placed) break;
        tried.push_back(at + "internal error: the route found fails its schedule");
        continue;
      }
      FleetFailure kind = FleetFailure::too_late;
      std::string why;
      switch (found.failure) {
        case SearchFailure::start_pads_held:
          kind = FleetFailure::start_pads_held;
          why = "every pad of its start hangar " + hangars[static_cast<std::size_t>(ends[k].start)].id + " is held at its release (" +
                minutes_text(spec.release_s) + ") by " + names_of(found.holders, scenario);
          break;
        case SearchFailure::goal_pads_held:
          kind = FleetFailure::goal_pads_held;
          // Another drone parks to the end on the goal it shares: no order lands both.
          if (!search.goal_dwell_s)
            shared_goal = shared_goal || std::any_of(found.holders.begin(), found.holders.end(), [&](std::size_t h) { return ends[h].goal == ends[k].goal; });
          why = "every pad of its goal " + hangars[static_cast<std::size_t>(ends[k].goal)].id + " is held to the end by " + names_of(found.holders, scenario) +
                (search.goal_dwell_s ? "" : " (drones park at their goal: fleet.goal_dwell_s is not set)");
          break;
        case SearchFailure::effort:
          kind = FleetFailure::effort;
          why = "the search gave up after " + std::to_string(found.expansions) + " steps";
          break;
        default: {
          // Is there a route at this layer at all? The route alone says (and why not: the leg with no path).
          const MissionResult static_route = alone.outcome.plan && layer == alone.outcome.plan->layer_m ? alone : planner.route(k, layer);
          if (!static_route.outcome.plan) {
            kind = FleetFailure::no_route;
            why = static_route.outcome.failure;
            break;
          }
          // The stays of the route alone and who holds their pads then.
          const MissionPlan& route = *static_route.outcome.plan;
          const RouteTiming timing = time_route(route, *static_route.schedule, std::vector<double>(route.legs.size(), 0.0), hangars,
                                                search.speed_mps, search.goal_dwell_s);
          why = "no arrival within " + minutes_text(options.max_delay_s) + " of its arrival alone";
          std::string held;
          for (std::size_t s = 1; s < timing.stays.size(); ++s) {
            const PadStay& stay = timing.stays[s];
            const int hangar = route.hangar_sequence[s];
            const auto by = reserved.pads.holders(hangar, stay.from_s, stay.to_s ? *stay.to_s + fleet.rules.pad_turnaround_s : kInf, k);
            if (by.size() >= static_cast<std::size_t>(reserved.pads.pads(hangar)))
              held += (held.empty() ? "" : "; ") + hangars[static_cast<std::size_t>(hangar)].id + " held by " + names_of(by, scenario);
          }
          why += held.empty() ? ": its route alone meets reserved flights" : ": on its route alone, " + held;
        }
      }
      if (!first_failure || *first_failure == FleetFailure::no_route) first_failure = kind;
      tried.push_back(at + why);
    }
    if (placed) {
      placed->result.coarse_sequence = alone.coarse_sequence;
      placed->result.priority = alone.priority;
      placed->result.layer_pinned = alone.layer_pinned;
      placed->result.assigned_layer_m = alone.assigned_layer_m;
      reserve(reserved, k, *placed);
      const double delay = alone.schedule ? placed->result.schedule->arrive_goal_s - alone.schedule->arrive_goal_s : 0.0;
      out.plan.delay_s[k] = std::fabs(delay) < 1e-6 ? 0.0 : delay;  // the same arrival summed in another order
      out.plan.timeline.missions[k] = std::move(placed->timed);
      for (PadBooking& b : placed->bookings) out.plan.timeline.bookings.push_back(std::move(b));
      result = std::move(placed->result);
      continue;
    }
    out.plan.failure[k] = first_failure.value_or(FleetFailure::too_late);
    // Its drone stays at its start; no pad waits for it at its goal.
    reserved.pads.release(k);
    hold_start(k);
    out.repairable[k] = out.plan.failure[k] != FleetFailure::no_route && !shared_goal;
    result.outcome.plan.reset();
    result.schedule.reset();
    result.outcome.failure = "mission " + spec.id + " fits at no layer:";
    for (const std::string& t : tried) result.outcome.failure += " " + t + ";";
    result.outcome.failure.pop_back();
  }
  std::stable_sort(out.plan.timeline.bookings.begin(), out.plan.timeline.bookings.end(),
                   [](const PadBooking& a, const PadBooking& b) { return a.from_s < b.from_s; });
  return out;
}

std::size_t planned_count(const FleetPlan& p) {
  return static_cast<std::size_t>(
      std::count_if(p.plan.missions.begin(), p.plan.missions.end(), [](const MissionResult& m) { return m.outcome.plan.has_value(); }));
}

}  // namespace

FleetConfig fleet_config(const Scenario& s) {
  return {{s.fleet.separation_m, s.fleet.vertical_separation_m, s.fleet.pad_turnaround_s}, s.fleet.goal_dwell_s, s.fleet.order, s.layers_m};
}

FleetPlan plan_fleet(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, const FleetPlanOptions& options) {
  ScenarioPlanner planner(scenario, world, ends, options.legs);
  const MissionsPlan isolated = planner.plan_isolated();
  const FleetConfig fleet = fleet_config(scenario);
  const FleetSearchConfig search{.rules = fleet.rules,
                                 .goal_dwell_s = fleet.goal_dwell_s,
                                 .speed_mps = scenario.drone.speed_mps,
                                 .energy = planner.energy(),
                                 .strategy = planner.strategy()};
  const std::size_t n = scenario.missions.size();

  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto p_of = [&](std::size_t k) { return isolated.missions[k].priority ? isolated.missions[k].priority->P : -1.0; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& ma = scenario.missions[a];
    const auto& mb = scenario.missions[b];
    if (fleet.order == FleetOrder::priority && p_of(a) != p_of(b)) return p_of(a) > p_of(b);
    if (ma.release_s != mb.release_s) return ma.release_s < mb.release_s;
    return ma.id < mb.id;
  });

  // Repair: the missions that found no room go first in another pass; a pass is kept only if it plans
  // more missions than the best before it.
  PassResult best = fleet_pass(scenario, fleet, world.hangars(), ends, planner, isolated, order, search, options);
  std::size_t passes = 1, expansions = best.plan.stats.expansions;
  for (std::size_t round = 0; round < options.repair_passes && !options.ground_delay; ++round) {
    std::vector<std::size_t> first, rest;
    for (std::size_t k : order) (best.repairable[k] ? first : rest).push_back(k);
    if (first.empty()) break;
    first.insert(first.end(), rest.begin(), rest.end());
    PassResult again = fleet_pass(scenario, fleet, world.hangars(), ends, planner, isolated, first, search, options);
    ++passes;
    expansions += again.plan.stats.expansions;
    if (planned_count(again.plan) <= planned_count(best.plan)) break;
    best = std::move(again);
    order = std::move(first);
  }
  best.plan.stats = {passes, planner.legs().planned(), planner.legs().from_store(), planner.legs().reused(), expansions};
  planner.save_legs();
  return std::move(best.plan);
}

}  // namespace hp
