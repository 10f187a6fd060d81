#include "hangarplan/planning/fleet_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>

#include "hangarplan/planning/fleet_timeline.h"

namespace hp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A drone standing on a pad: at which hangar, on which pad, until when that pad stays free for it.
struct Label {
  int hangar = 0;
  int pad = 0;
  double gap_until_s = kInf;
  double arrive_s = 0.0;
  double soc = 1.0;
  std::ptrdiff_t parent = -1;  // the label it took off from
  const PlannedLeg* leg = nullptr;
  double depart_parent_s = 0.0;  // its take-off from the parent
};

// A leg out of a label, evaluated: when it may take off, and the free gaps of the pads it may land on.
struct Takeoff {
  std::size_t label = 0;
  int to = 0;
  const PlannedLeg* leg = nullptr;
  double earliest_s = 0.0, latest_s = 0.0;  // the take-off window
  double flight_s = 0.0;
  double soc_land = 0.0;
  std::vector<std::vector<PadReservations::Gap>> gaps;  // per pad of `to`
  std::vector<std::pair<double, std::optional<double>>> cleared;  // clear_departure asked and answered (pads often share a gap start)
};

// A queue entry: a label to expand; an edge out of a label whose leg is not evaluated yet; or a
// landing in one gap of one pad of an evaluated take-off, whose conflicts are not checked yet. Later
// gaps are only looked at once the earlier ones are out of the queue: most never are.
struct Entry {
  enum class Kind { expand, edge, landing } kind = Kind::expand;
  double f = 0.0;
  std::size_t label = 0;  // expand, edge: the label; landing: the take-off
  int to = 0;             // edge: the hangar; landing: the pad
  std::size_t gap = 0;    // landing: the gap's index
  std::size_t order = 0;  // ties: first in, first out, so that results do not depend on the heap
  bool operator>(const Entry& o) const { return f != o.f ? f > o.f : order > o.order; }
};

// A lower bound of the time from a take-off on a leg to landing at the goal, by a backward Dijkstra
// over the legs (a state is a directed edge) from the goal, resumed on demand (as Silver's reverse
// resumable A*). A leg costs its lower-bound flight; between two legs the drone charges at least from
// the fullest it can land after the first (from a full battery, the straight hop drained) to the
// least target the second sets.
class TimeToGoal {
 public:
  TimeToGoal(const LayerNetwork& net, int goal)
      : net_(net), goal_(goal), settled_(net.to.size(), kInf), best_(net.to.size(), kInf), node_(static_cast<std::size_t>(net.graph.size()), kInf) {
    node_[static_cast<std::size_t>(goal)] = 0.0;
    for (std::size_t e = 0; e < net.to.size(); ++e)
      if (net.usable[e] && net.to[e] == goal && net.from[e] != goal) {
        best_[e] = net.flight_s[e];
        open_.push({best_[e], e});
      }
  }
  // From the take-off on edge e.
  double edge(std::size_t e) {
    while (settled_[e] == kInf && step()) {
    }
    return settled_[e];
  }
  // From standing at the hangar, charged as it needs (0 at the goal).
  double node(int v) {
    while (node_[static_cast<std::size_t>(v)] == kInf && step()) {
    }
    return node_[static_cast<std::size_t>(v)];
  }

 private:
  bool step() {
    while (!open_.empty()) {
      const auto [d, e] = open_.top();
      open_.pop();
      if (settled_[e] != kInf || d > best_[e]) continue;
      settled_[e] = d;
      const int v = net_.from[e];
      node_[static_cast<std::size_t>(v)] = std::min(node_[static_cast<std::size_t>(v)], d);
      // The legs that land on v: the edges back of v's own.
      for (std::size_t j = net_.first[static_cast<std::size_t>(v)]; j < net_.first[static_cast<std::size_t>(v) + 1]; ++j) {
        const std::size_t in = net_.back[j];
        if (in == LayerNetwork::kNone || !net_.usable[in] || net_.from[in] == goal_) continue;
        // A bound below the exact charge time by a hair, for the rounding of the potentials' difference.
        const double charge = std::max(0.0, (net_.target_potential[e] - net_.arrive_potential[in]) * (1.0 - 1e-9) - 1e-6);
        const double via = d + charge + net_.flight_s[in];
        if (via < best_[in]) {
          best_[in] = via;
          open_.push({via, in});
        }
      }
      return true;
    }
    return false;
  }

  const LayerNetwork& net_;
  int goal_;
  std::vector<double> settled_, best_, node_;
  std::priority_queue<std::pair<double, std::size_t>, std::vector<std::pair<double, std::size_t>>, std::greater<>> open_;
};

}  // namespace

LayerNetwork::LayerNetwork(HangarGraph g, const FleetSearchConfig& config) : graph(std::move(g)) {
  const ChargeProfile& profile = config.strategy.profile;
  for (int v = 0; v < graph.size(); ++v) {
    first.push_back(to.size());
    for (const HangarGraph::Edge& e : graph.edges(v)) {
      from.push_back(v);
      to.push_back(e.to);
      usable.push_back(!e.removed);
      flight_s.push_back(e.cost_m / config.speed_mps);
      arrive_potential.push_back(profile.charge_time_s(0.0, std::max(0.0, 1.0 - e.cost_m / config.energy.range_m)));
      target_potential.push_back(profile.charge_time_s(0.0, required_target_soc(config.strategy, config.energy, e.cost_m)));
    }
  }
  first.push_back(to.size());
  back.assign(to.size(), kNone);
  for (std::size_t e = 0; e < to.size(); ++e)
    for (std::size_t j = first[static_cast<std::size_t>(to[e])]; j < first[static_cast<std::size_t>(to[e]) + 1]; ++j)
      if (to[j] == from[e]) back[e] = j;
}

std::optional<double> clear_departure(const PlannedLeg& leg, double depart_s, double latest_s, const FlightIndex& flights,
                                      const FleetSearchConfig& config) {
  const auto& w = leg.waypoints_m;
  double d = depart_s;
  for (int round = 0; round < 100000 && d <= latest_s; ++round) {
    const std::vector<double> t = waypoint_times_s(w, d, config.speed_mps);
    std::optional<double> later;
    for (std::size_t i = 0; i + 1 < w.size() && !later; ++i) {
      const SegmentMotion m{w[i], w[i + 1], t[i], t[i + 1]};
      if (const auto c = flights.first_conflict(m)) later = d + delay_past(m, c->reserved, config.rules);
    }
    if (!later) return d;
    d = *later;
  }
  return std::nullopt;
}

SearchResult earliest_route(const RouteQuery& q, const LayerNetwork& net, LegLibrary& legs, const PadReservations& pads,
                            const FlightIndex& flights, const FleetSearchConfig& config) {
  const HangarGraph& graph = net.graph;
  SearchResult result;
  const double turnaround = pads.turnaround_s();
  const double speed = config.speed_mps;
  TimeToGoal to_goal(net, q.goal);
  // The bound on the arrival of a drone standing at a hangar.
  auto bound = [&](int hangar, double t) { return t + to_goal.node(hangar); };

  std::vector<Label> labels;
  std::vector<Takeoff> takeoffs;
  // Per (hangar, pad, gap start): the (arrival, SOC) of the labels kept there, for dominance.
  std::map<std::tuple<int, int, double>, std::vector<std::pair<double, double>>> kept;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::size_t order = 0;
  auto add = [&](const Label& l, double gap_from_s) {
    auto& here = kept[{l.hangar, l.pad, gap_from_s}];
    for (const auto& [t, soc] : here)
      if (t <= l.arrive_s && soc >= l.soc) return;
    here.emplace_back(l.arrive_s, l.soc);
    labels.push_back(l);
    open.push({Entry::Kind::expand, bound(l.hangar, l.arrive_s), labels.size() - 1, 0, 0, order++});
  };
  // The landing in gap g of the take-off's pad (or the first gap that can still hold it) into the queue,
  // with the earliest arrival the gap allows as its bound.
  auto push_landing = [&](std::size_t t, int pad, std::size_t g) {
    const Takeoff& off = takeoffs[t];
    const auto& gaps = off.gaps[static_cast<std::size_t>(pad)];
    for (; g < gaps.size(); ++g) {
      if (gaps[g].until_s <= off.earliest_s + off.flight_s + turnaround) continue;
      if (gaps[g].from_s > off.latest_s + off.flight_s) return;
      const double f = bound(off.to, std::max(off.earliest_s + off.flight_s, gaps[g].from_s));
      if (f > q.deadline_s) return;
      open.push({Entry::Kind::landing, f, t, pad, g, order++});
      return;
    }
  };

  // The goal must have a pad that stays free long enough after the release at all.
  bool goal_open = false;
  for (int p = 0; p < pads.pads(q.goal) && !goal_open; ++p)
    for (const auto& g : pads.gaps(q.goal, p, q.owner))
      if (g.until_s > q.release_s && (config.goal_dwell_s ? g.until_s - std::max(g.from_s, q.release_s) >= *config.goal_dwell_s + turnaround
                                                          : g.until_s == kInf))
        goal_open = true;
  if (!goal_open) {
    result.failure = SearchFailure::goal_pads_held;
    result.holders = pads.holders(q.goal, q.release_s, kInf, q.owner);
    return result;
  }
  for (int p = 0; p < pads.pads(q.start); ++p)
    if (const auto g = pads.gap_at(q.start, p, q.release_s, q.owner); g && g->until_s >= q.release_s + turnaround)
      add({q.start, p, g->until_s, q.release_s, config.energy.start_soc, -1, nullptr, 0.0}, g->from_s);
  if (labels.empty()) {
    result.failure = SearchFailure::start_pads_held;
    result.holders = pads.holders(q.start, q.release_s, q.release_s + turnaround, q.owner);
    return result;
  }

  while (!open.empty()) {
    if (++result.expansions > config.max_expansions) {
      result.failure = SearchFailure::effort;
      return result;
    }
    const Entry e = open.top();
    open.pop();
    if (e.kind == Entry::Kind::landing) {
      const Takeoff& off = takeoffs[e.label];
      const PadReservations::Gap g = off.gaps[static_cast<std::size_t>(e.to)][e.gap];
      push_landing(e.label, e.to, e.gap + 1);
      const double asked = std::max(off.earliest_s, g.from_s - off.flight_s);
      auto& cleared = takeoffs[e.label].cleared;
      auto memo = std::find_if(cleared.begin(), cleared.end(), [&](const auto& c) { return c.first == asked; });
      if (memo == cleared.end()) memo = cleared.insert(cleared.end(), {asked, clear_departure(*off.leg, asked, off.latest_s, flights, config)});
      const std::optional<double> depart = memo->second;
      if (!depart) continue;
      // The landing time as the plan will compute it (the same sums, from the take-off).
      const double arrive = waypoint_times_s(off.leg->waypoints_m, *depart, speed).back();
      if (arrive < g.from_s) continue;  // rounding: the next gap's turn
      const double stay_end =
          off.to == q.goal ? (config.goal_dwell_s ? arrive + *config.goal_dwell_s + turnaround : kInf) : arrive + turnaround;
      if (stay_end > g.until_s || bound(off.to, arrive) > q.deadline_s) continue;
      add({off.to, e.to, g.until_s, arrive, off.soc_land, static_cast<std::ptrdiff_t>(off.label), off.leg, *depart}, g.from_s);
      continue;
    }
    const Label here = labels[e.label];
    if (e.kind == Entry::Kind::expand) {
      if (here.hangar == q.goal) {
        TimedRoute route;
        for (std::ptrdiff_t k = static_cast<std::ptrdiff_t>(e.label); k >= 0; k = labels[static_cast<std::size_t>(k)].parent) {
          const Label& l = labels[static_cast<std::size_t>(k)];
          route.hangars.push_back(l.hangar);
          route.pads.push_back(l.pad);
          if (l.leg) {
            route.legs.push_back(l.leg);
            route.depart_s.push_back(l.depart_parent_s);
            route.arrive_s.push_back(l.arrive_s);
          }
        }
        for (auto* v : {&route.depart_s, &route.arrive_s}) std::reverse(v->begin(), v->end());
        std::reverse(route.hangars.begin(), route.hangars.end());
        std::reverse(route.pads.begin(), route.pads.end());
        std::reverse(route.legs.begin(), route.legs.end());
        result.route = std::move(route);
        return result;
      }
      const std::size_t first = net.first[static_cast<std::size_t>(here.hangar)];
      for (std::size_t id = first; id < net.first[static_cast<std::size_t>(here.hangar) + 1]; ++id) {
        if (!net.usable[id]) continue;
        // The least charge before this leg (none at the start), then the bound from its take-off.
        const double charge = here.parent < 0 ? 0.0
                                              : config.strategy.profile.charge_time_s(
                                                    here.soc, required_target_soc(config.strategy, config.energy, graph.edges(here.hangar)[id - first].cost_m));
        const double f = here.arrive_s + charge + to_goal.edge(id);
        if (f <= q.deadline_s) open.push({Entry::Kind::edge, f, e.label, net.to[id], 0, order++});
      }
      continue;
    }
    // A lazy edge: its leg, the charge before it, and the pads' gaps it may land in.
    const LegResult& leg = legs.leg(q.layer_m, here.hangar, e.to);
    if (!leg.ok()) continue;
    const PlannedLeg& planned = *leg.leg;
    const double drain = planned.length_m / config.energy.range_m;
    const bool at_start = here.parent < 0;
    const double soc_depart =
        at_start ? here.soc : std::max(here.soc, required_target_soc(config.strategy, config.energy, planned.length_m));
    if (soc_depart - drain < config.energy.reserve_soc - 1e-12) continue;
    const double charge = at_start ? 0.0 : config.strategy.profile.charge_time_s(here.soc, soc_depart);
    Takeoff off{e.label, e.to, &planned, here.arrive_s + charge, here.gap_until_s - turnaround,
                waypoint_times_s(planned.waypoints_m, 0.0, speed).back(), soc_depart - drain, {}};
    if (off.earliest_s > off.latest_s) continue;
    for (int p = 0; p < pads.pads(e.to); ++p) off.gaps.push_back(pads.gaps(e.to, p, q.owner));
    takeoffs.push_back(std::move(off));
    for (int p = 0; p < pads.pads(e.to); ++p) push_landing(takeoffs.size() - 1, p, 0);
  }
  result.failure = SearchFailure::too_late;
  return result;
}

}  // namespace hp
