#include "hangarplan/planning/fleet_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "hangarplan/planning/flight_index.h"

namespace hp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// What the missions planned so far hold: flight segments and, per hangar and pad, the times it is
// held ([from, to + turnaround), to = infinity for a drone parked at its goal), with whose drone.
// Every mission's start pad is held at its release before any mission is fitted (a drone stands
// there), so that no mission plans a stop onto a pad another drone starts from.
class Reservations {
 public:
  Reservations(const std::vector<Hangar>& hangars, const FleetRules& rules) : rules_(rules), flights_(rules) {
    for (const Hangar& h : hangars) pads_[h.id].resize(static_cast<std::size_t>(std::max(1, h.pads)));
  }

  // A pad of the hangar free over the stay, or when the earliest one frees up (infinity: never).
  struct PadAnswer {
    std::optional<int> pad;
    double free_from_s = kInf;
  };
  // owner: the mission asking, whose own holds do not count.
  PadAnswer find_pad(const std::string& hangar, double from_s, std::optional<double> to_s, std::size_t owner) const {
    const double end = to_s ? *to_s + rules_.pad_turnaround_s : kInf;
    PadAnswer a;
    const auto& pads = pads_.at(hangar);
    for (std::size_t p = 0; p < pads.size(); ++p) {
      double blocked_until = -kInf;
      for (const Hold& h : pads[p])
        if (h.owner != owner && h.from_s < end && from_s < h.until_s) blocked_until = std::max(blocked_until, h.until_s);
      if (blocked_until == -kInf) return {static_cast<int>(p), from_s};
      a.free_from_s = std::min(a.free_from_s, blocked_until);
    }
    return a;
  }

  // The first reserved flight segment the motion conflicts with, and when that conflict ends.
  std::optional<FlightIndex::Conflict> flight_conflict(const SegmentMotion& m) const { return flights_.first_conflict(m); }

  void hold(const std::string& hangar, int pad, double from_s, std::optional<double> to_s, std::size_t owner) {
    pads_.at(hangar)[static_cast<std::size_t>(pad)].push_back({from_s, to_s ? *to_s + rules_.pad_turnaround_s : kInf, owner});
  }
  // Drops every hold of the owner's (its start pad held in advance, before its real holds go in).
  void release(std::size_t owner) {
    for (auto& [hangar, pads] : pads_)
      for (auto& holds : pads) holds.erase(std::remove_if(holds.begin(), holds.end(), [&](const Hold& h) { return h.owner == owner; }), holds.end());
  }
  void fly(const SegmentMotion& m) { flights_.add(m); }

 private:
  struct Hold {
    double from_s, until_s;
    std::size_t owner;
  };
  FleetRules rules_;
  std::map<std::string, std::vector<std::vector<Hold>>> pads_;
  FlightIndex flights_;
};

struct Fit {
  std::vector<double> waits;
  RouteTiming timing;
  std::vector<int> pads;  // per stay
  std::string failure;
  std::optional<int> blocked_stop;  // the hangar (index) of a stop whose pads kept it out, if that was why
  bool start_pad_ran_out = false;   // a pad of the start hangar was free at the release, but not to the take-off
  std::optional<int> waited_stop;   // the hangar (index) of the first stop it waited for a pad at
  bool ok() const { return failure.empty(); }
  double arrival_s() const { return timing.stays.back().from_s; }
};

// The smallest waits (greedy, earliest conflict first) that fit the route around the reservations:
// each conflict delays the take-off before it, or with start_only the first take-off (the whole route).
Fit fit_route(std::size_t owner, const MissionPlan& m, const Schedule& s, const Reservations& reserved, const std::vector<Hangar>& hangars,
              const Scenario& scenario, double max_delay_s, bool start_only) {
  Fit fit;
  fit.waits.assign(m.legs.size(), 0.0);
  const FleetRules scenario_rules{scenario.fleet.separation_m, scenario.fleet.vertical_separation_m, scenario.fleet.pad_turnaround_s};
  std::optional<int> stop_waited;  // the stop whose pads the last wait was for
  // A later take-off leaves the legs before it and the stays before its own as they were (and clean):
  // each round checks from the take-off delayed last.
  std::size_t resume = 0;
  for (int round = 0; round < 100000; ++round) {
    fit.timing = time_route(m, s, fit.waits, hangars, scenario.drone.speed_mps, scenario.fleet.goal_dwell_s);
    fit.pads.resize(resume);
    std::optional<std::size_t> late_leg;  // the take-off to delay, and by how much
    double delay = 0.0;
    std::string why;
    for (std::size_t k = resume; k < fit.timing.stays.size() && !late_leg; ++k) {
      const PadStay& stay = fit.timing.stays[k];
      const auto answer = reserved.find_pad(stay.hangar, stay.from_s, stay.to_s, owner);
      if (!answer.pad) {
        if (k == 0) {
          fit.start_pad_ran_out = reserved.find_pad(stay.hangar, stay.from_s, stay.from_s, owner).pad.has_value();
          fit.failure = fit.start_pad_ran_out
                            ? "no pad of its start hangar " + stay.hangar + " stays free from its release (" + minutes_text(stay.from_s) +
                                  ") to its take-off (" + minutes_text(*stay.to_s) + ")"
                            : "every pad of its start hangar " + stay.hangar + " is held at its release (" + minutes_text(stay.from_s) + ")";
          return fit;
        }
        const bool stop = k < m.legs.size();
        if (answer.free_from_s == kInf) {
          fit.failure = "every pad of " + stay.hangar + " is held to the end by drones parked there";
          if (stop) fit.blocked_stop = m.hangar_sequence[k];
          return fit;
        }
        if (stop) {
          stop_waited = m.hangar_sequence[k];
          if (!fit.waited_stop) fit.waited_stop = stop_waited;
        }
        // Land later: delay the take-off before it until a pad is free at the landing.
        late_leg = k - 1;
        delay = std::max(1.0, answer.free_from_s - stay.from_s);
        why = "no free pad at " + stay.hangar;
        break;
      }
      fit.pads.push_back(*answer.pad);
      if (k >= m.legs.size()) break;
      const auto& times = fit.timing.leg_times_s[k];
      const auto& w = m.legs[k].waypoints_m;
      for (std::size_t i = 0; i + 1 < w.size(); ++i)
        if (const auto c = reserved.flight_conflict({w[i], w[i + 1], times[i], times[i + 1]})) {
          late_leg = k;
          delay = delay_past({w[i], w[i + 1], times[i], times[i + 1]}, c->reserved, scenario_rules);
          why = "leg " + hangars[m.legs[k].from].id + "->" + hangars[m.legs[k].to].id + " meets a reserved flight";
          break;
        }
    }
    if (!late_leg) return fit;
    resume = start_only ? 0 : *late_leg;
    fit.waits[resume] += delay;
    if (std::accumulate(fit.waits.begin(), fit.waits.end(), 0.0) > max_delay_s) {
      fit.failure = why + " within a delay of " + minutes_text(max_delay_s);
      fit.blocked_stop = why.rfind("no free pad", 0) == 0 ? stop_waited : std::nullopt;
      return fit;
    }
  }
  fit.failure = "no fit after 100000 tries";
  return fit;
}

// The layers a mission tries: its own first, then the others, nearest first (lower on a tie); a
// pinned layer, or in the ground-delay baseline, its own only.
std::vector<int> layers_to_try(const Scenario& s, const MissionResult& r, bool ground_delay) {
  if (r.layer_pinned || ground_delay) return {r.assigned_layer_m};
  std::vector<int> layers = s.layers_m;
  std::stable_sort(layers.begin(), layers.end(), [&](int a, int b) {
    return std::abs(a - r.assigned_layer_m) < std::abs(b - r.assigned_layer_m);
  });
  return layers;
}

// One pass of prioritized planning over the isolated plan. held_to_end: missions whose start pad is
// held for them from the release until they are fitted (they ran out of start pad in a pass before).
// short_start: set for the missions that fit nowhere because their start pad could not be held from
// release to take-off.
FleetPlan fleet_pass(const Scenario& scenario, const std::vector<Hangar>& hangars, const std::vector<MissionEnds>& ends,
                     ScenarioPlanner& planner, const MissionsPlan& isolated, const std::vector<std::size_t>& order,
                     const std::vector<bool>& held_to_end, std::vector<bool>& short_start, const FleetPlanOptions& options) {
  const std::size_t n = scenario.missions.size();
  FleetPlan out{isolated, {std::vector<std::optional<TimedMission>>(n), {}}, std::vector<double>(n, 0.0)};
  Reservations reserved(hangars, {scenario.fleet.separation_m, scenario.fleet.vertical_separation_m, scenario.fleet.pad_turnaround_s});

  // Every start pad held at the release (for held_to_end: from the release on, or at the release if
  // no pad is free that long), in priority order.
  for (std::size_t k : order) {
    if (!isolated.missions[k].coarse_sequence) continue;
    const std::string& start = hangars[ends[k].start].id;
    const double release = scenario.missions[k].release_s;
    const std::optional<double> hold_to = held_to_end[k] ? std::nullopt : std::optional<double>(release);
    for (const std::optional<double> until : {hold_to, std::optional<double>(release)})
      if (const auto answer = reserved.find_pad(start, release, until, k); answer.pad) {
        reserved.hold(start, *answer.pad, release, until, k);
        break;
      }
  }
  for (std::size_t k : order) {
    const MissionResult& alone = isolated.missions[k];
    MissionResult& result = out.plan.missions[k];
    if (!alone.coarse_sequence) continue;  // unreachable: its failure stands
    std::vector<std::string> tried;
    bool placed = false;
    bool start_ran_out = false;
    for (int layer : layers_to_try(scenario, alone, options.ground_delay)) {
      // At each layer: the route, and while a stop's pads keep it out, another hangar sequence without
      // it; each route fitted with waits before any take-off and with a wait at the start only; the
      // earliest arrival of those kept. A fit that waited for a stop's pad is also tried once round it.
      std::vector<int> avoid;
      MissionResult candidate;
      Fit fit;  // the fit with waits before any take-off (the ground-delay baseline: at the start only)
      std::optional<std::pair<MissionResult, Fit>> best;
      bool detoured = false;
      auto keep_if_earlier = [&](const Fit& f) {
        if (f.ok() && (!best || f.arrival_s() < best->second.arrival_s())) best = {candidate, f};
      };
      for (;;) {
        candidate = layer == alone.assigned_layer_m && avoid.empty() ? alone : planner.route(k, layer, avoid);
        if (!candidate.outcome.plan) break;
        fit = fit_route(k, *candidate.outcome.plan, *candidate.schedule, reserved, hangars, scenario, options.max_delay_s, options.ground_delay);
        keep_if_earlier(fit);
        if (options.ground_delay) break;
        // Waiting at the start only differs where the fit waited at a stop (or found no fit).
        if (!fit.ok() || std::any_of(fit.waits.begin() + 1, fit.waits.end(), [](double w) { return w > 0.0; }))
          keep_if_earlier(fit_route(k, *candidate.outcome.plan, *candidate.schedule, reserved, hangars, scenario, options.max_delay_s, true));
        if (avoid.size() >= options.max_avoided_stops) break;
        // A fit that failed goes round the stop that kept it out, or else the first it waited for.
        const std::optional<int> culprit = fit.blocked_stop ? fit.blocked_stop : fit.waited_stop;
        if (!fit.ok() && culprit && std::find(avoid.begin(), avoid.end(), *culprit) == avoid.end()) {
          avoid.push_back(*culprit);
        } else if (fit.ok() && fit.waited_stop && !detoured) {
          avoid.push_back(*fit.waited_stop);
          detoured = true;
        } else {
          break;
        }
      }
      if (best) {
        candidate = std::move(best->first);
        fit = std::move(best->second);
      }
      if (!candidate.outcome.plan) {
        tried.push_back(std::to_string(layer) + " m: " + candidate.outcome.failure);
        continue;
      }
      if (!fit.ok()) {
        start_ran_out = start_ran_out || fit.start_pad_ran_out;
        tried.push_back(std::to_string(layer) + " m: " + fit.failure);
        continue;
      }
      // Reserve it, and put the waits into its schedule.
      const MissionPlan& m = *candidate.outcome.plan;
      reserved.release(k);
      for (std::size_t s = 0; s < fit.timing.stays.size(); ++s) {
        const PadStay& stay = fit.timing.stays[s];
        reserved.hold(stay.hangar, fit.pads[s], stay.from_s, stay.to_s, k);
        out.timeline.bookings.push_back({stay.hangar, fit.pads[s], m.id, stay.from_s, stay.to_s});
      }
      for (std::size_t leg = 0; leg < m.legs.size(); ++leg)
        for (std::size_t i = 0; i + 1 < m.legs[leg].waypoints_m.size(); ++i)
          reserved.fly({m.legs[leg].waypoints_m[i], m.legs[leg].waypoints_m[i + 1], fit.timing.leg_times_s[leg][i],
                        fit.timing.leg_times_s[leg][i + 1]});
      Schedule& schedule = *candidate.schedule;
      for (std::size_t s = 0; s < schedule.stops.size(); ++s) {
        schedule.stops[s].arrive_s = fit.timing.stays[s + 1].from_s;
        schedule.stops[s].depart_s = *fit.timing.stays[s + 1].to_s;
      }
      schedule.arrive_goal_s = fit.timing.stays.back().from_s;
      schedule.total_s = schedule.arrive_goal_s - schedule.release_s;
      const double delay = alone.schedule ? schedule.arrive_goal_s - alone.schedule->arrive_goal_s : 0.0;
      out.delay_s[k] = std::fabs(delay) < 1e-6 ? 0.0 : delay;  // the same arrival summed in another order
      out.timeline.missions[k] =
          TimedMission{fit.timing.leg_times_s, fit.waits.front(), std::vector<double>(fit.waits.begin() + 1, fit.waits.end())};
      candidate.coarse_sequence = alone.coarse_sequence;
      candidate.priority = alone.priority;
      candidate.assigned_layer_m = alone.assigned_layer_m;
      result = std::move(candidate);
      placed = true;
      break;
    }
    if (placed) continue;
    short_start[k] = start_ran_out;
    result.outcome.plan.reset();
    result.schedule.reset();
    result.outcome.failure = "mission " + scenario.missions[k].id + " fits at no layer:";
    for (const std::string& t : tried) result.outcome.failure += " " + t + ";";
    result.outcome.failure.pop_back();
  }
  std::stable_sort(out.timeline.bookings.begin(), out.timeline.bookings.end(),
                   [](const PadBooking& a, const PadBooking& b) { return a.from_s < b.from_s; });
  return out;
}

}  // namespace

FleetPlan plan_fleet(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, const FleetPlanOptions& options) {
  ScenarioPlanner planner(scenario, world, ends);
  const MissionsPlan isolated = planner.plan_isolated();
  const std::size_t n = scenario.missions.size();

  // The paper's priority order: P descending, ties by release, then id.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto p_of = [&](std::size_t k) { return isolated.missions[k].priority ? isolated.missions[k].priority->P : -1.0; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& ma = scenario.missions[a];
    const auto& mb = scenario.missions[b];
    if (p_of(a) != p_of(b)) return p_of(a) > p_of(b);
    if (ma.release_s != mb.release_s) return ma.release_s < mb.release_s;
    return ma.id < mb.id;
  });

  // A mission whose start pad ran out before its take-off gets its start pad to itself in another
  // pass (the missions before it plan around it), until no new such mission turns up; the pass that
  // plans the most missions is kept (the first of those).
  std::vector<bool> held_to_end(n, false);
  std::optional<FleetPlan> best;
  std::size_t best_planned = 0;
  for (;;) {
    std::vector<bool> short_start(n, false);
    FleetPlan plan = fleet_pass(scenario, world.hangars(), ends, planner, isolated, order, held_to_end, short_start, options);
    const auto planned = static_cast<std::size_t>(std::count_if(plan.plan.missions.begin(), plan.plan.missions.end(),
                                                                [](const MissionResult& m) { return m.outcome.plan.has_value(); }));
    if (!best || planned > best_planned) {
      best = std::move(plan);
      best_planned = planned;
    }
    bool again = false;
    for (std::size_t k = 0; k < n; ++k)
      if (short_start[k] && !held_to_end[k]) again = held_to_end[k] = true;
    if (!again) return std::move(*best);
  }
}

}  // namespace hp
