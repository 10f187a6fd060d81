#include "hangarplan/planning/fleet_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "hangarplan/geometry/parallel.h"
#include "hangarplan/planning/fleet_search.h"
#include "hangarplan/planning/fleet_reservations.h"

namespace hp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A mission as the passes see it: who, between which hangars (indices), from when.
struct FleetMission {
  std::string id;
  int start = 0, goal = 0;
  double release_s = 0.0;
};

// A mission inserted: its route, schedule and timeline, with the holds and flights to reserve.
struct Inserted {
  MissionResult result;
  TimedMission timed;
  std::vector<PadBooking> bookings;
  std::vector<int> booking_hangars;  // per booking, the hangar's index
};

// The route the search found as the plan's types: legs, the schedule with its waits, the pads held.
std::optional<Inserted> insert_route(const TimedRoute& route, const FleetMission& m, int layer_m, const std::vector<Hangar>& hangars,
                                     const FleetSearchConfig& config) {
  Inserted in;
  MissionPlan plan{m.id, layer_m, route.hangars, 0.0, {}, 0};
  std::vector<double> lengths;
  for (const PlannedLeg* leg : route.legs) {
    plan.legs.push_back(*leg);
    plan.coarse_length_m += distance(hangars[static_cast<std::size_t>(leg->from)].xy(), hangars[static_cast<std::size_t>(leg->to)].xy());
    lengths.push_back(leg->length_m);
  }
  Schedule schedule = schedule_mission(lengths, m.release_s, config.energy, config.strategy, config.min_stop_s);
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

// The mission's flight, segment by segment, at its times.
template <class F>
bool any_segment(const Inserted& in, F f) {
  return any_flight_segment(in.result.outcome.plan->legs, in.timed, f);
}

void reserve(FleetReservations& reserved, std::size_t owner, const Inserted& in) {
  reserved.pads.release(owner);
  for (std::size_t b = 0; b < in.bookings.size(); ++b)
    reserved.pads.hold(in.booking_hangars[b], in.bookings[b].pad, in.bookings[b].from_s, in.bookings[b].to_s, owner);
  any_segment(in, [&](const SegmentMotion& m) {
    reserved.flights.add(m);
    return false;
  });
}

// The ground-delay baseline: the route alone, its whole wait at the start, until every stay has a
// free pad and every leg a clear sky.
std::optional<Inserted> ground_delay_fit(std::size_t owner, const MissionResult& alone, const FleetMission& spec, const FleetReservations& reserved,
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
  std::vector<std::optional<Inserted>> placed;  // per mission: what was kept, for the repair pass after
};

// What the passes read, and nothing else of the scenario: the fleet's rules and layers, the missions,
// the hangars, the isolated plan (each mission's baseline and layer), the search's configuration.
struct FleetInputs {
  const FleetConfig& fleet;
  const std::vector<Hangar>& hangars;
  std::vector<FleetMission> missions;
  const MissionsPlan& isolated;
  FleetSearchConfig search;
  // The search's at the layers after one whose search gave up: the gap it could not get past is most
  // often the goal's pads, which every layer shares, so the others get only the exact bound's effort.
  FleetSearchConfig search_after_effort;
  const FleetPlanOptions& options;
  unsigned workers = 0;  // threads for the searches ahead (0: one per core; 1 where the world takes one query at a time)
};

// A layer's network, and its legs by edge, shared by the searches of every pass (and, in a session,
// of every call).
struct LayerSearch {
  LayerSearch(HangarGraph graph, const FleetSearchConfig& config, LegLibrary& library, int layer_m)
      : net(std::move(graph), config), legs(net, library, layer_m) {}
  LayerNetwork net;
  NetworkLegs legs;
};
using LayerSearches = std::map<int, LayerSearch>;

// The search counts of a pass (or an attempt) added to those of the passes before.
void add_search_counts(FleetStats& to, const FleetStats& more) {
  to.expansions += more.expansions;
  to.searches += more.searches;
  to.searches_unproven += more.searches_unproven;
  to.routes_kept += more.routes_kept;
}

// Missions are searched kSearchAhead at a time, on every core, against the reservations before the
// first of them; then, in order, each route found is kept if it still fits the reservations of those
// kept before it in the window (it is then the earliest against them too: they only took room away,
// but for the stretch of a parked drone's goal pad between the earliest landing its early hold
// assumed and its landing, which is not looked at again), else searched again. The window is fixed,
// so the plan does not depend on the number of cores.
constexpr std::size_t kSearchAhead = 8;

// One pass: every mission inserted in an order against those before it.
class FleetPass {
 public:
  // Plans against what `reserved` holds, and leaves in it what it plans (owned by the missions' indices).
  // before: a repair pass's, the pass it repairs; a mission whose route there still fits keeps it.
  FleetPass(const FleetInputs& in, ScenarioPlanner& planner, FleetReservations& reserved, LayerSearches& layers, const PassResult* before = nullptr)
      : in_(in), planner_(planner), reserved_(reserved), layers_(layers), before_(before) {}
  PassResult run(const std::vector<std::size_t>& order);

 private:
  // A layer that has no route for the mission: the search's answer, explained when the attempt is
  // kept (against what is reserved then), or why not already.
  struct Miss {
    int layer = 0;
    std::optional<SearchResult> found;
    std::optional<FleetFailure> kind;
    std::string why;
  };
  struct Attempt {
    FleetStats searched;  // its searches: expansions, searches, searches_unproven
    bool kept_before = false;  // placed: the route of the pass before
    std::optional<Inserted> placed;
    std::vector<Miss> misses;
    // By explain, from the misses:
    std::vector<std::string> tried;  // per layer tried: why not
    std::optional<FleetFailure> failure;  // the first layer's kind that is not no_route, else no_route
    bool shared_goal = false;  // its goal is one another drone parks on to the end
  };
  void hold_start(std::size_t k);
  void hold_goal(std::size_t k);
  // What others booked meanwhile; whether there was any.
  bool add_booked(const std::vector<BookedMission>& booked);
  // Up to five owners' ids, for reasons.
  std::string names_of(const std::vector<std::size_t>& owners) const;
  // The mission's route at the first layer that has one (the misses unexplained).
  Attempt insert(std::size_t k);
  // Why the attempt placed nothing: its misses explained against what is reserved now.
  void explain(std::size_t k, Attempt& attempt);
  // The world's check of every leg the route flies (leg.check set); why not, if one fails it.
  std::optional<std::string> check_flown(Inserted& placed, int layer);
  // Whether the route still fits what is reserved now.
  bool fits(const Inserted& placed, std::size_t k) const;
  void keep(std::size_t k, Inserted& placed, PassResult& out);
  // Why the search found no route at the layer, typed and for people.
  std::pair<FleetFailure, std::string> why_not(std::size_t k, int layer, const SearchResult& found, Attempt& attempt);
  LayerSearch& network(int layer);
  double straight_m(std::size_t k) const {
    return distance(in_.hangars[static_cast<std::size_t>(in_.missions[k].start)].xy(), in_.hangars[static_cast<std::size_t>(in_.missions[k].goal)].xy());
  }

  const FleetInputs& in_;
  ScenarioPlanner& planner_;
  FleetReservations& reserved_;
  LayerSearches& layers_;  // every layer's, built before the searches ahead
  const PassResult* before_;
};

bool FleetPass::add_booked(const std::vector<BookedMission>& booked) {
  for (const BookedMission& b : booked) reserved_.add(b);
  return !booked.empty();
}

std::string FleetPass::names_of(const std::vector<std::size_t>& owners) const {
  auto name = [&](std::size_t owner) -> const std::string& {
    return owner < in_.missions.size() ? in_.missions[owner].id : reserved_.booked_id(owner);
  };
  std::string out;
  for (std::size_t k = 0; k < owners.size() && k < 5; ++k) out += (k ? ", " : "") + name(owners[k]);
  if (owners.size() > 5) out += " and " + std::to_string(owners.size() - 5) + " more";
  return out;
}

LayerSearch& FleetPass::network(int layer) {
  auto it = layers_.find(layer);
  if (it == layers_.end()) it = layers_.try_emplace(layer, planner_.mission_planner().layer_graph(layer), in_.search, planner_.legs(), layer).first;
  return it->second;
}

// Every start pad held at the release, in the order, so that no mission plans a stop onto a pad
// another drone starts from.
void FleetPass::hold_start(std::size_t k) {
  const FleetMission& m = in_.missions[k];
  if (const auto pad = reserved_.pads.free_pad(m.start, m.release_s, m.release_s, k)) reserved_.pads.hold(m.start, *pad, m.release_s, m.release_s, k);
}

// A drone that parks at its goal to the end holds its pad from the earliest it could land there (the
// straight flight from the release), so that no mission before it in the order plans a stop onto a
// pad a drone will come to rest on.
void FleetPass::hold_goal(std::size_t k) {
  const FleetMission& m = in_.missions[k];
  const double from = m.release_s + straight_m(k) / in_.search.speed_mps;
  if (const auto pad = reserved_.pads.free_pad(m.goal, from, std::nullopt, k)) reserved_.pads.hold(m.goal, *pad, from, std::nullopt, k);
}

std::pair<FleetFailure, std::string> FleetPass::why_not(std::size_t k, int layer, const SearchResult& found, Attempt& attempt) {
  const FleetMission& m = in_.missions[k];
  const std::string& start = in_.hangars[static_cast<std::size_t>(m.start)].id;
  const std::string& goal = in_.hangars[static_cast<std::size_t>(m.goal)].id;
  switch (found.failure) {
    case SearchFailure::start_pads_held:
      return {FleetFailure::start_pads_held, "every pad of its start hangar " + start + " is held at its release (" + minutes_text(m.release_s) +
                                                 ") by " + names_of(found.holders)};
    case SearchFailure::goal_pads_held:
      // Another drone parks to the end on the goal it shares: no order lands both.
      if (!in_.search.goal_dwell_s)
        attempt.shared_goal = attempt.shared_goal ||
                              std::any_of(found.holders.begin(), found.holders.end(),
                                          [&](std::size_t h) { return h < in_.missions.size() && in_.missions[h].goal == m.goal; });
      return {FleetFailure::goal_pads_held, "every pad of its goal " + goal + " is held to the end by " + names_of(found.holders) +
                                                (in_.search.goal_dwell_s ? "" : " (drones park at their goal: fleet.goal_dwell_s is not set)")};
    case SearchFailure::effort:
      return {FleetFailure::effort, "the search gave up after " + std::to_string(found.expansions) + " steps"};
    default: break;
  }
  // Is there a route at this layer at all? The route alone says (and why not: the leg with no path).
  const MissionResult& alone = in_.isolated.missions[k];
  const MissionResult static_route = alone.outcome.plan && layer == alone.outcome.plan->layer_m ? alone : planner_.route(k, layer);
  if (!static_route.outcome.plan) return {FleetFailure::no_route, static_route.outcome.failure};
  // The stays of the route alone and who holds their pads then.
  const MissionPlan& route = *static_route.outcome.plan;
  const RouteTiming timing = time_route(route, *static_route.schedule, std::vector<double>(route.legs.size(), 0.0), in_.hangars,
                                        in_.search.speed_mps, in_.search.goal_dwell_s);
  std::string why = "no arrival within " + minutes_text(in_.options.max_delay_s) + " of its arrival alone";
  std::string held;
  for (std::size_t s = 1; s < timing.stays.size(); ++s) {
    const PadStay& stay = timing.stays[s];
    const int hangar = route.hangar_sequence[s];
    const auto by = reserved_.pads.holders(hangar, stay.from_s, stay.to_s ? *stay.to_s + in_.fleet.rules.pad_turnaround_s : kInf, k);
    if (by.size() >= static_cast<std::size_t>(reserved_.pads.pads(hangar)))
      held += (held.empty() ? "" : "; ") + in_.hangars[static_cast<std::size_t>(hangar)].id + " held by " + names_of(by);
  }
  why += held.empty() ? ": its route alone meets reserved flights" : ": on its route alone, " + held;
  return {FleetFailure::too_late, why};
}

FleetPass::Attempt FleetPass::insert(std::size_t k) {
  const MissionResult& alone = in_.isolated.missions[k];
  const FleetMission& m = in_.missions[k];
  const FleetPlanOptions& options = in_.options;
  // The latest arrival: max_delay_s after its arrival alone (or, unplanned alone, after a generous bound).
  const double deadline =
      (alone.schedule ? alone.schedule->arrive_goal_s : m.release_s + 3.0 * straight_m(k) / in_.search.speed_mps + 3600.0) + options.max_delay_s;
  Attempt attempt;
  const std::vector<int> layers = options.ground_delay ? std::vector<int>{alone.outcome.plan ? alone.outcome.plan->layer_m : alone.assigned_layer_m}
                                                       : layers_to_try(in_.fleet.layers_m, alone.assigned_layer_m, alone.layer_pinned);
  for (int layer : layers) {
    if (options.ground_delay) {
      if (alone.outcome.plan) attempt.placed = ground_delay_fit(k, alone, m, reserved_, in_.hangars, in_.search, deadline);
      if (attempt.placed) return attempt;
      attempt.misses.push_back({layer, std::nullopt, alone.outcome.plan ? FleetFailure::too_late : FleetFailure::no_route,
                                alone.outcome.plan ? "no start within a delay of " + minutes_text(options.max_delay_s) : alone.outcome.failure});
      continue;
    }
    LayerSearch& at_layer = network(layer);
    const bool gave_up = std::any_of(attempt.misses.begin(), attempt.misses.end(),
                                     [](const Miss& miss) { return miss.found && miss.found->failure == SearchFailure::effort; });
    SearchResult found = earliest_route({k, m.start, m.goal, m.release_s, deadline}, at_layer.net, at_layer.legs, reserved_.pads, reserved_.flights,
                                        gave_up ? in_.search_after_effort : in_.search);
    attempt.searched.expansions += found.expansions;
    ++attempt.searched.searches;
    attempt.searched.searches_unproven += found.route && !found.proven_earliest ? 1 : 0;
    if (!found.route) {
      attempt.misses.push_back({layer, std::move(found), std::nullopt, {}});
      continue;
    }
    attempt.placed = insert_route(*found.route, m, layer, in_.hangars, in_.search);
    if (!attempt.placed) {
      attempt.misses.push_back({layer, std::nullopt, std::nullopt, "internal error: the route found fails its schedule"});
      continue;
    }
    if (std::optional<std::string> problem = check_flown(*attempt.placed, layer)) {
      attempt.placed.reset();
      attempt.misses.push_back({layer, std::nullopt, FleetFailure::no_route, std::move(*problem)});
      continue;
    }
    return attempt;
  }
  return attempt;
}

void FleetPass::explain(std::size_t k, Attempt& attempt) {
  for (Miss& miss : attempt.misses) {
    if (miss.found) std::tie(miss.kind, miss.why) = why_not(k, miss.layer, *miss.found, attempt);
    if (miss.kind && (!attempt.failure || *attempt.failure == FleetFailure::no_route)) attempt.failure = miss.kind;
    attempt.tried.push_back(std::to_string(miss.layer) + " m: " + miss.why);
  }
}

std::optional<std::string> FleetPass::check_flown(Inserted& placed, int layer) {
  for (PlannedLeg& leg : placed.result.outcome.plan->legs) {
    leg.check = planner_.legs().flown_check(layer, leg.from, leg.to);
    if (!leg.check.collision_free) return in_.hangars[static_cast<std::size_t>(leg.from)].id + "->" + in_.hangars[static_cast<std::size_t>(leg.to)].id + ": " + leg.check.problem;
  }
  return std::nullopt;
}

RouteFootprint footprint(const Inserted& placed) {
  RouteFootprint out{placed.booking_hangars, {}, {}};
  for (const PadBooking& b : placed.bookings) out.held_s.emplace_back(b.from_s, b.to_s);
  any_segment(placed, [&](const SegmentMotion& m) {
    out.flights.push_back(m);
    return false;
  });
  return out;
}

bool FleetPass::fits(const Inserted& placed, std::size_t k) const {
  for (std::size_t b = 0; b < placed.bookings.size(); ++b)
    if (!reserved_.pads.pad_free(placed.booking_hangars[b], placed.bookings[b].pad, placed.bookings[b].from_s, placed.bookings[b].to_s, k))
      return false;
  return !any_segment(placed, [&](const SegmentMotion& m) { return reserved_.flights.first_conflict(m).has_value(); });
}

void FleetPass::keep(std::size_t k, Inserted& placed, PassResult& out) {
  const MissionResult& alone = in_.isolated.missions[k];
  placed.result.coarse_sequence = alone.coarse_sequence;
  placed.result.priority = alone.priority;
  placed.result.layer_pinned = alone.layer_pinned;
  placed.result.assigned_layer_m = alone.assigned_layer_m;
  if (alone.outcome.plan) placed.result.alone = AloneRoute{alone.outcome.plan->layer_m, alone.outcome.plan->hangar_sequence};
  reserve(reserved_, k, placed);
  out.placed[k] = placed;
  const double delay = alone.schedule ? placed.result.schedule->arrive_goal_s - alone.schedule->arrive_goal_s : 0.0;
  out.plan.delay_s[k] = std::fabs(delay) < 1e-6 ? 0.0 : delay;  // the same arrival summed in another order
  if (FleetLedger* ledger = in_.options.ledger) ledger->commit({k, placed.result, placed.timed, placed.bookings, out.plan.delay_s[k]});
  out.plan.timeline.missions[k] = std::move(placed.timed);
  for (PadBooking& b : placed.bookings) out.plan.timeline.bookings.push_back(std::move(b));
  out.plan.plan.missions[k] = std::move(placed.result);
}

PassResult FleetPass::run(const std::vector<std::size_t>& order) {
  const std::size_t n = in_.missions.size();
  FleetLedger* const ledger = in_.options.ledger;
  const MissionsPlan& isolated = in_.isolated;
  PassResult out{{isolated, {std::vector<std::optional<TimedMission>>(n), {}}, std::vector<double>(n, 0.0), std::vector<FleetFailure>(n, FleetFailure::none), {}},
                 std::vector<bool>(n, false), std::vector<std::optional<Inserted>>(n)};
  // Where a drone parks at its goal, its early hold there gives way to its landing: what is reserved
  // may shrink as a mission is kept. Else it only grows in a pass, and a mission found nowhere ahead
  // is found nowhere after those kept before it in the window either (but for a search's effort).
  const bool only_grows = in_.fleet.goal_dwell_s.has_value();
  for (std::size_t k : order)
    if (isolated.missions[k].coarse_sequence) hold_start(k);
  if (!in_.fleet.goal_dwell_s)
    for (std::size_t k : order)
      if (isolated.missions[k].coarse_sequence) hold_goal(k);
  for (int layer : in_.fleet.layers_m) network(layer);
  for (std::size_t first = 0; first < order.size(); first += kSearchAhead) {
    if (in_.options.progress) in_.options.progress->progress("fleet pass", static_cast<double>(first) / static_cast<double>(order.size()));
    const std::size_t count = std::min(kSearchAhead, order.size() - first);
    std::vector<Attempt> ahead(count);
    if (!in_.options.ground_delay)
      parallel_for(count, in_.workers, [&](std::size_t j) {
        // The first of the window is searched against what is reserved now: its result is final.
        const std::size_t k = order[first + j];
        if (!isolated.missions[k].coarse_sequence) return;
        if (before_ && before_->placed[k] && fits(*before_->placed[k], k)) {
          ahead[j].placed = before_->placed[k];
          ahead[j].kept_before = true;
        } else {
          ahead[j] = insert(k);
        }
      });
    for (std::size_t j = 0; j < count; ++j) {
      const std::size_t k = order[first + j];
      if (!isolated.missions[k].coarse_sequence) {
        out.plan.failure[k] = FleetFailure::no_route;
        continue;  // unreachable: its failure stands
      }
      add_search_counts(out.plan.stats, ahead[j].searched);
      // What others booked since: it only takes room away, as the missions kept before in the window do.
      LedgerLock lock;
      if (ledger) {
        const std::optional<RouteFootprint> where = ahead[j].placed ? std::optional(footprint(*ahead[j].placed)) : std::nullopt;
        lock = ledger->lock(k, where ? &*where : nullptr);
      }
      const bool changed = add_booked(lock.booked);
      const bool final = !in_.options.ground_delay &&
                         ((j == 0 && !changed) || (ahead[j].placed ? fits(*ahead[j].placed, k) : only_grows));
      Attempt attempt;
      if (!lock.refusal) {
        attempt = final ? std::move(ahead[j]) : insert(k);
        if (!final) add_search_counts(out.plan.stats, attempt.searched);
      }
      // A route found anew may go where the lock does not reach: locked there too (at the third time,
      // the whole ledger), it is checked again against what that lock shows. The route found ahead
      // (final) is the one the lock was taken for, as is one that still fits the lock taken for it.
      bool covered = final;
      for (int round = 0; ledger && !lock.refusal && attempt.placed && !covered; ++round) {
        const RouteFootprint where = footprint(*attempt.placed);
        if (ledger->covers(where)) break;
        lock = ledger->lock(k, round < 2 ? &where : nullptr);
        covered = !(add_booked(lock.booked) && !lock.refusal && !fits(*attempt.placed, k));
        if (!covered) {
          attempt = insert(k);
          add_search_counts(out.plan.stats, attempt.searched);
        }
      }
      if (lock.refusal) {
        attempt = {};
        attempt.failure = FleetFailure::refused;
        attempt.tried = {*lock.refusal};
      }
      if (attempt.placed) {
        out.plan.stats.routes_kept += attempt.kept_before ? 1 : 0;
        keep(k, *attempt.placed, out);
        continue;
      }
      if (!lock.refusal) explain(k, attempt);
      if (ledger) ledger->refuse(k);
      out.plan.failure[k] = attempt.failure.value_or(FleetFailure::too_late);
      // Its drone stays at its start; no pad waits for it at its goal.
      if (!only_grows) {
        reserved_.pads.release(k);
        hold_start(k);
      }
      out.repairable[k] = out.plan.failure[k] != FleetFailure::no_route && out.plan.failure[k] != FleetFailure::refused && !attempt.shared_goal;
      MissionResult& result = out.plan.plan.missions[k];
      result.outcome.plan.reset();
      result.schedule.reset();
      result.outcome.failure = "mission " + in_.missions[k].id + (lock.refusal ? ":" : " fits at no layer:");
      for (const std::string& t : attempt.tried) result.outcome.failure += " " + t + ";";
      result.outcome.failure.pop_back();
    }
  }
  std::stable_sort(out.plan.timeline.bookings.begin(), out.plan.timeline.bookings.end(),
                   [](const PadBooking& a, const PadBooking& b) { return a.from_s < b.from_s; });
  return out;
}

std::size_t planned_count(const FleetPlan& p) {
  return static_cast<std::size_t>(
      std::count_if(p.plan.missions.begin(), p.plan.missions.end(), [](const MissionResult& m) { return m.outcome.plan.has_value(); }));
}

// The passes' inputs from the scenario, its planner and its isolated plan (fleet and isolated are
// referred to, not copied).
FleetInputs fleet_inputs(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, const FleetConfig& fleet,
                         const MissionsPlan& isolated, const ScenarioPlanner& planner, const FleetPlanOptions& options) {
  const FleetSearchConfig search{.rules = fleet.rules,
                                 .goal_dwell_s = fleet.goal_dwell_s,
                                 .speed_mps = scenario.drone.speed_mps,
                                 .energy = planner.energy(),
                                 .strategy = planner.strategy(),
                                 .min_stop_s = scenario.charging.min_stop_s};
  FleetSearchConfig after_effort = search;
  after_effort.max_expansions = std::min(search.max_expansions, search.exact_expansions);
  FleetInputs in{fleet, world.hangars(), {}, isolated, search, after_effort, options, world.concurrent_queries() ? options.workers : 1u};
  for (std::size_t k = 0; k < scenario.missions.size(); ++k)
    in.missions.push_back({scenario.missions[k].id, ends[k].start, ends[k].goal, scenario.missions[k].release_s});
  return in;
}

// The fleet's order: the paper's priority P (or release time), ties by release, then id.
std::vector<std::size_t> fleet_order(const FleetInputs& in) {
  std::vector<std::size_t> order(in.missions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto p_of = [&](std::size_t k) { return in.isolated.missions[k].priority ? in.isolated.missions[k].priority->P : -1.0; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const FleetMission& ma = in.missions[a];
    const FleetMission& mb = in.missions[b];
    if (in.fleet.order == FleetOrder::priority && p_of(a) != p_of(b)) return p_of(a) > p_of(b);
    if (ma.release_s != mb.release_s) return ma.release_s < mb.release_s;
    return ma.id < mb.id;
  });
  return order;
}


// The passes' search counts with the leg library's.
FleetStats run_stats(std::size_t passes, LegLibrary& legs, const FleetStats& searched) {
  return {passes, legs.planned(), legs.from_store(), legs.reused(), searched.expansions, searched.searches, searched.searches_unproven, searched.routes_kept};
}

}  // namespace

FleetConfig fleet_config(const Scenario& s) {
  return {s.fleet.rules,
          s.fleet.goal_dwell_s,
          s.fleet.order,
          s.layers_m};
}

FleetPlan plan_fleet(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, const FleetPlanOptions& options) {
  ScenarioPlanner planner(scenario, world, ends, options.legs);
  const MissionsPlan isolated = planner.plan_isolated();
  const FleetConfig fleet = fleet_config(scenario);
  const FleetInputs in = fleet_inputs(scenario, world, ends, fleet, isolated, planner, options);
  std::vector<std::size_t> order = fleet_order(in);
  LayerSearches layers;
  // Each pass from what is booked outside it.
  auto pass = [&](const std::vector<std::size_t>& in_order, const PassResult* before) {
    FleetReservations reserved(world.hangars(), fleet.rules);
    for (const BookedMission& b : options.booked) reserved.add(b);
    return FleetPass(in, planner, reserved, layers, before).run(in_order);
  };

  // Repair: the missions that found no room go first in another pass, where the others keep their
  // routes of the pass before where those still fit; a pass is kept only if it plans more missions
  // than the best before it.
  PassResult best = pass(order, nullptr);
  std::size_t passes = 1;
  FleetStats searched = best.plan.stats;
  for (std::size_t round = 0; round < options.repair_passes && !options.ground_delay && !options.ledger; ++round) {
    std::vector<std::size_t> first, rest;
    for (std::size_t k : order) (best.repairable[k] ? first : rest).push_back(k);
    if (first.empty()) break;
    first.insert(first.end(), rest.begin(), rest.end());
    PassResult again = pass(first, &best);
    ++passes;
    add_search_counts(searched, again.plan.stats);
    if (planned_count(again.plan) <= planned_count(best.plan)) break;
    best = std::move(again);
    order = std::move(first);
  }
  best.plan.stats = run_stats(passes, planner.legs(), searched);
  planner.save_legs();
  return std::move(best.plan);
}

struct FleetSession::State {
  State(const Scenario& settings, const World& w, const LegStoreOptions& legs)
      : world(w), network(settings, w, legs), reserved(std::make_unique<FleetReservations>(w.hangars(), settings.fleet.rules)), rules(settings.fleet.rules) {}
  const World& world;
  NetworkPlanner network;
  LayerSearches layers;
  std::unique_ptr<FleetReservations> reserved;
  FleetRules rules;
};

FleetSession::FleetSession(const Scenario& settings, const World& world, const LegStoreOptions& legs)
    : state_(std::make_unique<State>(settings, world, legs)) {}

FleetSession::~FleetSession() { state_->network.save_legs(); }

void FleetSession::add_booked(const BookedMission& booked) { state_->reserved->add(booked); }

void FleetSession::clear_booked() { state_->reserved = std::make_unique<FleetReservations>(state_->world.hangars(), state_->rules); }

FleetPlan FleetSession::plan(const Scenario& orders, const std::vector<MissionEnds>& ends, const FleetPlanOptions& options) {
  ScenarioPlanner planner(orders, state_->world, ends, state_->network);
  const MissionsPlan isolated = planner.plan_isolated();
  const FleetConfig fleet = fleet_config(orders);
  const FleetInputs in = fleet_inputs(orders, state_->world, ends, fleet, isolated, planner, options);
  for (const BookedMission& b : options.booked) state_->reserved->add(b);
  PassResult result = FleetPass(in, planner, *state_->reserved, state_->layers).run(fleet_order(in));
  // What was kept stays reserved for the calls after, as booked; the rest of the pass's holds go.
  for (std::size_t k = 0; k < in.missions.size(); ++k) {
    if (result.plan.plan.missions[k].outcome.plan) state_->reserved->rebook(k, in.missions[k].id);
    else state_->reserved->pads.release(k);
  }
  result.plan.stats = run_stats(1, planner.legs(), result.plan.stats);
  return std::move(result.plan);
}

}  // namespace hp
