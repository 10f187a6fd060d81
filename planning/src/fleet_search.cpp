#include "hangarplan/planning/fleet_search.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>

#include "hangarplan/planning/fleet_timeline.h"

namespace hp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Gap = PadReservations::Gap;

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

// A leg out of a label, evaluated: when it may take off, and where it lands.
struct Takeoff {
  std::size_t label = 0;
  int to = 0;
  const PlannedLeg* leg = nullptr;
  double earliest_s = 0.0, latest_s = 0.0;  // the take-off window
  double flight_s = 0.0;
  double soc_land = 0.0;
  std::vector<std::pair<double, std::optional<double>>> cleared = {};  // clear_departure asked and answered (pads often share a gap start)
};

// A queue entry: a label to expand; an edge out of a label whose leg is not evaluated yet; or a
// landing in one gap of one pad of an evaluated take-off, whose conflicts are not checked yet.
// 32 bits a field (a search stops long before 2^32 entries): the queue's sifting moves these.
//
// f is the bound on the arrival, raised to the first time at or after it at which a drone may land on
// the goal and stay there (a pad free from then for its dwell and the turnaround): no arrival through
// the entry is earlier (raised only to the start of the goal's first gap long enough from the
// release, a gap the drone could not reach in time, the search went through every detour shorter than
// the wait and gave up on one in eight of 2 000 missions of the 100 km² dock network). Of entries with
// the same key, one whose key is its own bound comes out by the least time still to go. Where the goal
// is held, many entries share a raised key (a plateau): there the drone that can stand nearest that
// time (its pad's gap, then the straight flight to the goal) comes out first, so that a route that
// waits for the goal is found before the hops round the city that cannot wait either (by the least
// time to go, 47 searches of those 2 000 missions still gave up on such plateaus; 3 now). Then first
// in, first out, so that results do not depend on the heap.
struct Entry {
  enum class Kind : std::uint8_t { expand, edge, landing };
  double f = 0.0;
  float to_go_s = 0.0f;     // what orders equal keys (see push; its rounding only orders ties)
  std::uint32_t order = 0;
  std::uint32_t item = 0;   // expand, edge: the label; landing: the take-off
  std::uint32_t where = 0;  // edge: the edge's id; landing: the pad
  std::uint32_t gap = 0;    // landing: the gap's index
  Kind kind = Kind::expand;
  bool exact = true;  // edge: f is TimeToGoal's bound (else the cheap one expand puts it in with)
  bool operator>(const Entry& o) const {
    if (f != o.f) return f > o.f;
    return to_go_s != o.to_go_s ? to_go_s > o.to_go_s : order > o.order;
  }
};

// Arrivals kept at one hangar, by until when their pad stays free; per such time, the (arrival, SOC)
// of those kept, for dominance.
struct KeptAt {
  struct Group {
    double until_s = kInf;
    bool start = false;  // a drone at its start does not charge there: compared only with another such
    std::vector<std::pair<double, double>> arrivals;  // (arrive_s, soc)
  };
  std::vector<Group> groups;

  bool dominates(bool start, double arrive_s, double soc, double until_s) const {
    for (const Group& g : groups)
      if (g.start == start && g.until_s >= until_s)
        for (const auto& [t, s] : g.arrivals)
          if (t <= arrive_s && s >= soc) return true;
    return false;
  }
  void keep(bool start, double arrive_s, double soc, double until_s) {
    for (Group& g : groups)
      if (g.start == start && g.until_s == until_s) {
        g.arrivals.emplace_back(arrive_s, soc);
        return;
      }
    groups.push_back({until_s, start, {{arrive_s, soc}}});
  }
};

class RouteSearch {
 public:
  RouteSearch(const RouteQuery& q, const LayerNetwork& net, NetworkLegs& legs, const PadReservations& pads, const FlightIndex& flights,
              const FleetSearchConfig& config)
      : q_(q),
        net_(net),
        legs_(legs),
        pads_(pads),
        flights_(flights),
        config_(config),
        turnaround_s_(pads.turnaround_s()),
        to_goal_(net, q.start, q.goal, config),
        kept_(static_cast<std::size_t>(net.graph.size())),
        gaps_(static_cast<std::size_t>(net.graph.size())),
        straight_to_goal_s_(static_cast<std::size_t>(net.graph.size())) {
    const Vec2 goal = net.graph.hangar(q.goal).xy();
    for (int v = 0; v < net.graph.size(); ++v)
      straight_to_goal_s_[static_cast<std::size_t>(v)] =
          distance(net.graph.hangar(v).xy(), goal) / config.speed_mps * (1.0 - 1e-9) + (v == q.goal ? 0.0 : config.min_stop_s);
  }

  SearchResult run();

 private:
  // The bound on the arrival of a drone standing at a hangar.
  double bound(int hangar, double t) { return t + to_goal_.node(hangar); }
  // The latest landing on the goal of a drone standing at the hangar until a pad's gap ends.
  double reach(double gap_until_s, int hangar) const { return gap_until_s - turnaround_s_ + straight_to_goal_s_[static_cast<std::size_t>(hangar)]; }
  // The free gaps of the hangar's pads (the mission's own holds not counted), per pad; read once.
  const std::vector<std::vector<Gap>>& gaps(int hangar);
  void add(const Label& l);
  void push_landing(std::size_t takeoff, std::size_t pad, std::size_t gap);
  void land(const Entry& e);
  void expand(const Entry& e);
  // The least time the drone stands before it takes off on the edge: the charge to the target of the
  // leg's lower bound, or the least stop if longer; 0 at the start.
  double stop_before(const Label& here, std::size_t edge) const;
  void take_off(const Entry& e);
  TimedRoute route_to(std::size_t label) const;

  const RouteQuery& q_;
  const LayerNetwork& net_;
  NetworkLegs& legs_;
  const PadReservations& pads_;
  const FlightIndex& flights_;
  const FleetSearchConfig& config_;
  const double turnaround_s_;
  TimeToGoal to_goal_;
  std::vector<Label> labels_;
  std::vector<Takeoff> takeoffs_;
  std::vector<KeptAt> kept_;                              // per hangar
  std::vector<std::vector<std::vector<Gap>>> gaps_;       // per hangar, per pad (empty: not read yet)
  std::vector<double> straight_to_goal_s_;                // per hangar: the least stop there and the straight flight on (a hair below, for rounding)
  // The entry's key from its time and the bound on its arrival; false (and nothing pushed) past the deadline.
  // reach_s: the latest the drone could land on the goal, flying on straight from the latest it may
  // stand where the entry leaves it (only to order entries that share a raised key).
  bool push(Entry::Kind kind, double now_s, double bound_s, double reach_s, std::size_t item, std::size_t where = 0, std::size_t gap = 0,
            bool exact = true) {
    const double f = goal_floor(bound_s);
    if (f > q_.deadline_s) return false;
    // Off a plateau, the least time still to go first; on one (f raised above the bound), the entry
    // whose drone can stand nearest f: the one that can wait until it may land comes out first.
    const double to_go = f > bound_s ? f - std::min(f, std::max(now_s, reach_s)) : bound_s - now_s;
    const bool to_goal = (kind == Entry::Kind::edge ? net_.to[where] : kind == Entry::Kind::landing ? takeoffs_[item].to : -1) == q_.goal;
    (to_goal ? to_goal_open_ : open_)
        .push({f, static_cast<float>(to_go), order_++, static_cast<std::uint32_t>(item), static_cast<std::uint32_t>(where),
               static_cast<std::uint32_t>(gap), kind, exact});
    return true;
  }
  // The next entry: the least of both queues (one order: they are one queue split in two); past the
  // exact bound, those that fly to the goal first.
  Entry pop(bool hurry) {
    auto& from = !to_goal_open_.empty() && (open_.empty() || hurry || open_.top() > to_goal_open_.top()) ? to_goal_open_ : open_;
    const Entry e = from.top();
    from.pop();
    return e;
  }
  // The times a drone may land on the goal and stay there (its dwell and the turnaround) on one pad,
  // as closed windows in order, merged; the first such time at or after t (infinity: none).
  std::vector<std::pair<double, double>> goal_windows_;
  double goal_floor(double t) const {
    const auto w = std::lower_bound(goal_windows_.begin(), goal_windows_.end(), t, [](const auto& window, double v) { return window.second < v; });
    return w == goal_windows_.end() ? kInf : std::max(t, w->first);
  }
  // The queue, as two: the edges into the goal and the landings on it, and the rest.
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open_, to_goal_open_;
  std::uint32_t order_ = 0;
  std::ptrdiff_t earliest_at_goal_ = -1;  // the label of the earliest arrival at the goal added (-1: none)
};

const std::vector<std::vector<Gap>>& RouteSearch::gaps(int hangar) {
  auto& at = gaps_[static_cast<std::size_t>(hangar)];
  if (at.empty())
    for (int p = 0; p < pads_.pads(hangar); ++p) at.push_back(pads_.gaps(hangar, p, q_.owner));
  return at;
}

void RouteSearch::add(const Label& l) {
  const bool start = l.parent < 0;
  KeptAt& kept = kept_[static_cast<std::size_t>(l.hangar)];
  if (kept.dominates(start, l.arrive_s, l.soc, l.gap_until_s)) return;
  kept.keep(start, l.arrive_s, l.soc, l.gap_until_s);
  labels_.push_back(l);
  if (l.hangar == q_.goal && (earliest_at_goal_ < 0 || l.arrive_s < labels_[static_cast<std::size_t>(earliest_at_goal_)].arrive_s))
    earliest_at_goal_ = static_cast<std::ptrdiff_t>(labels_.size() - 1);
  push(Entry::Kind::expand, l.arrive_s, bound(l.hangar, l.arrive_s), reach(l.gap_until_s, l.hangar), labels_.size() - 1);
}

// The landing in gap g of the take-off's pad (or the first later gap that can still hold it) into the
// queue, with the earliest arrival the gap allows as its bound.
void RouteSearch::push_landing(std::size_t t, std::size_t pad, std::size_t g) {
  const Takeoff& off = takeoffs_[t];
  const std::vector<Gap>& free = gaps(off.to)[pad];
  // The stay it lands for: a gap that cannot hold it from the earliest landing in it is passed over
  // here, not after its flight is cleared (land() would refuse it then; a hair for the sums' rounding).
  const double stay_s = (off.to == q_.goal ? (config_.goal_dwell_s ? *config_.goal_dwell_s : kInf) : config_.min_stop_s) + turnaround_s_;
  for (; g < free.size(); ++g) {
    if (free[g].until_s <= off.earliest_s + off.flight_s + turnaround_s_) continue;
    if (free[g].from_s > off.latest_s + off.flight_s) return;
    const double now = std::max(off.earliest_s + off.flight_s, free[g].from_s);
    if (now + stay_s > free[g].until_s + 1e-6) continue;
    // Dominated now, dominated when it comes out (what is kept only grows): land() would pass it by.
    if (kept_[static_cast<std::size_t>(off.to)].dominates(false, now, off.soc_land, free[g].until_s)) continue;
    push(Entry::Kind::landing, now, bound(off.to, now), reach(free[g].until_s, off.to), t, pad, g);
    return;
  }
}

void RouteSearch::land(const Entry& e) {
  const Gap g = gaps(takeoffs_[e.item].to)[e.where][e.gap];
  push_landing(e.item, e.where, e.gap + 1);
  Takeoff& off = takeoffs_[e.item];
  // Dominated at its earliest landing already: no need to clear its flight.
  if (kept_[static_cast<std::size_t>(off.to)].dominates(false, std::max(off.earliest_s + off.flight_s, g.from_s), off.soc_land, g.until_s)) return;
  const double asked = std::max(off.earliest_s, g.from_s - off.flight_s);
  auto memo = std::find_if(off.cleared.begin(), off.cleared.end(), [&](const auto& c) { return c.first == asked; });
  if (memo == off.cleared.end()) memo = off.cleared.insert(off.cleared.end(), {asked, clear_departure(*off.leg, asked, off.latest_s, flights_, config_)});
  const std::optional<double> depart = memo->second;
  if (!depart) return;
  // The landing time as the plan will compute it (the same sums, from the take-off).
  const double arrive = landing_time_s(off.leg->waypoints_m, *depart, config_.speed_mps);
  if (arrive < g.from_s) return;  // rounding: the next gap's turn
  const double stay_end =
      off.to == q_.goal ? (config_.goal_dwell_s ? arrive + *config_.goal_dwell_s + turnaround_s_ : kInf) : arrive + config_.min_stop_s + turnaround_s_;
  if (stay_end > g.until_s || bound(off.to, arrive) > q_.deadline_s) return;
  add({off.to, static_cast<int>(e.where), g.until_s, arrive, off.soc_land, static_cast<std::ptrdiff_t>(off.label), off.leg, *depart});
}

double RouteSearch::stop_before(const Label& here, std::size_t id) const {
  if (here.parent < 0) return 0.0;  // no charging at the start
  return std::max(config_.min_stop_s, config_.strategy.profile.charge_time_s(here.soc, net_.target_soc[id]));
}

// The edges out of a label go into the queue with TimeToGoal's bound if it is settled already, else
// with a cheap one: the least stop before the leg, its lower-bound flight, and the least stop and
// the straight flight on from where it lands. The full bound (the charging still to come) is asked only when such an
// entry comes out: where hops need no charging (a city within one battery) most edges never do, and
// the backward search stays small.
void RouteSearch::expand(const Entry& e) {
  const Label& here = labels_[e.item];
  const auto hangar = static_cast<std::size_t>(here.hangar);
  for (std::size_t id = net_.first[hangar]; id < net_.first[hangar + 1]; ++id) {
    if (!net_.usable[id]) continue;
    const double stop = stop_before(here, id);
    const std::optional<double> known = to_goal_.settled(id);
    const double f = here.arrive_s + stop + (known ? *known : net_.flight_s[id] + straight_to_goal_s_[static_cast<std::size_t>(net_.to[id])]);
    push(Entry::Kind::edge, here.arrive_s, f, reach(here.gap_until_s, net_.to[id]) + net_.flight_s[id], e.item, id, 0, known.has_value());
  }
}

// A lazy edge: its leg, the charge before it, and the pads it may land on.
void RouteSearch::take_off(const Entry& e) {
  const Label& here = labels_[e.item];
  const LegResult& leg = legs_.leg(e.where);
  if (!leg.ok()) return;
  const PlannedLeg& planned = *leg.leg;
  const double drain = planned.length_m / config_.energy.range_m;
  const bool at_start = here.parent < 0;
  const double soc_depart = at_start ? here.soc : std::max(here.soc, required_target_soc(config_.strategy, config_.energy, planned.length_m));
  if (soc_depart - drain < config_.energy.reserve_soc - 1e-12) return;
  const double charge = at_start ? 0.0 : std::max(config_.min_stop_s, config_.strategy.profile.charge_time_s(here.soc, soc_depart));
  Takeoff off{e.item, net_.to[e.where], &planned, here.arrive_s + charge, here.gap_until_s - turnaround_s_,
              landing_time_s(planned.waypoints_m, 0.0, config_.speed_mps), soc_depart - drain};
  if (off.earliest_s > off.latest_s) return;
  takeoffs_.push_back(std::move(off));
  for (std::size_t p = 0; p < gaps(takeoffs_.back().to).size(); ++p) push_landing(takeoffs_.size() - 1, p, 0);
}

TimedRoute RouteSearch::route_to(std::size_t label) const {
  TimedRoute route;
  for (std::ptrdiff_t k = static_cast<std::ptrdiff_t>(label); k >= 0; k = labels_[static_cast<std::size_t>(k)].parent) {
    const Label& l = labels_[static_cast<std::size_t>(k)];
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
  return route;
}

SearchResult RouteSearch::run() {
  SearchResult result;
  // The goal must have a pad that stays free long enough after the release at all.
  const double stay_s = config_.goal_dwell_s ? *config_.goal_dwell_s + turnaround_s_ : kInf;
  for (const std::vector<Gap>& free : gaps(q_.goal))
    for (const Gap& g : free)
      if (g.until_s == kInf) goal_windows_.emplace_back(g.from_s, kInf);
      else if (stay_s < kInf && g.until_s - stay_s + 1e-6 >= g.from_s) goal_windows_.emplace_back(g.from_s, g.until_s - stay_s + 1e-6);  // a hair for the sums' rounding
  std::sort(goal_windows_.begin(), goal_windows_.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& w : goal_windows_)
    if (!merged.empty() && w.first <= merged.back().second) merged.back().second = std::max(merged.back().second, w.second);
    else merged.push_back(w);
  goal_windows_ = std::move(merged);
  if (goal_floor(q_.release_s) == kInf) {
    result.failure = SearchFailure::goal_pads_held;
    result.holders = pads_.holders(q_.goal, q_.release_s, kInf, q_.owner);
    return result;
  }
  for (int p = 0; p < pads_.pads(q_.start); ++p)
    if (const auto g = pads_.gap_at(q_.start, p, q_.release_s, q_.owner); g && g->until_s >= q_.release_s + turnaround_s_)
      add({q_.start, p, g->until_s, q_.release_s, config_.energy.start_soc, -1, nullptr, 0.0});
  if (labels_.empty()) {
    result.failure = SearchFailure::start_pads_held;
    result.holders = pads_.holders(q_.start, q_.release_s, q_.release_s + turnaround_s_, q_.owner);
    return result;
  }
  while (!open_.empty() || !to_goal_open_.empty()) {
    if (++result.expansions > config_.exact_expansions && earliest_at_goal_ >= 0) {
      result.route = route_to(static_cast<std::size_t>(earliest_at_goal_));
      result.proven_earliest = false;
      return result;
    }
    if (result.expansions > config_.max_expansions) {
      result.failure = SearchFailure::effort;
      return result;
    }
    const Entry e = pop(result.expansions > config_.exact_expansions);
    switch (e.kind) {
      case Entry::Kind::landing: land(e); break;
      case Entry::Kind::edge:
        if (!e.exact) {
          // Its exact bound now; back into the queue if that is later than what comes out next.
          const Label& from = labels_[e.item];
          const double f = from.arrive_s + stop_before(from, e.where) + to_goal_.edge(e.where);
          if (goal_floor(f) > q_.deadline_s) break;
          if (goal_floor(f) > e.f) {
            push(Entry::Kind::edge, from.arrive_s, f, reach(from.gap_until_s, net_.to[e.where]) + net_.flight_s[e.where], e.item, e.where);
            break;
          }
        }
        take_off(e);
        break;
      case Entry::Kind::expand:
        if (labels_[e.item].hangar == q_.goal) {
          result.route = route_to(e.item);
          return result;
        }
        expand(e);
        break;
    }
  }
  result.failure = SearchFailure::too_late;
  return result;
}

}  // namespace

std::optional<double> clear_departure(const PlannedLeg& leg, double depart_s, double latest_s, const FlightIndex& flights,
                                      const FleetSearchConfig& config) {
  const auto& w = leg.waypoints_m;
  double d = depart_s;
  for (int round = 0; round < 100000 && d <= latest_s; ++round) {
    std::optional<double> later;
    // The segments' times as waypoint_times_s sums them.
    double t0 = d;
    for (std::size_t i = 0; i + 1 < w.size() && !later; ++i) {
      const double t1 = t0 + distance(w[i], w[i + 1]) / config.speed_mps;
      const SegmentMotion m{w[i], w[i + 1], t0, t1};
      if (const auto c = flights.first_conflict(m)) later = d + delay_past(m, c->reserved, config.rules);
      t0 = t1;
    }
    if (!later) return d;
    d = *later;
  }
  return std::nullopt;
}

SearchResult earliest_route(const RouteQuery& q, const LayerNetwork& net, NetworkLegs& legs, const PadReservations& pads,
                            const FlightIndex& flights, const FleetSearchConfig& config) {
  return RouteSearch(q, net, legs, pads, flights, config).run();
}

}  // namespace hp
