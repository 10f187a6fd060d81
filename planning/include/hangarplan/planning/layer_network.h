#pragma once
// A layer's hangar network as the fleet search reads it, and the search's bound on the time still to
// go. LayerNetwork is built once per layer and read only (safe to share between threads);
// NetworkLegs is safe for concurrent use; TimeToGoal is one search's own (not for concurrent use).

#include <atomic>
#include <cstddef>
#include <memory>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "hangarplan/charging/strategy.h"
#include "hangarplan/charging/timeline.h"
#include "hangarplan/planning/fleet_check.h"
#include "hangarplan/planning/hangar_graph.h"
#include "hangarplan/planning/leg_library.h"

namespace hp {

struct FleetSearchConfig {
  FleetRules rules;                    // separation and turnaround
  std::optional<double> goal_dwell_s;  // how long a drone holds its goal's pad; none: to the end
  double speed_mps = 10.0;
  EnergyModel energy;
  ChargingStrategy strategy;
  double min_stop_s = 0.0;  // the least time on a stop's pad, landing to take-off (charging meanwhile)
  std::size_t max_expansions = 500000;  // queue entries taken out, per search: the effort bound
  // Entries taken out within which an arrival is proven the earliest; past them, a search that has
  // found an arrival at the goal takes the earliest so far (SearchResult::proven_earliest false).
  std::size_t exact_expansions = 50000;
};

// A layer's hangar graph (MissionPlanner::layer_graph: lower-bound costs) and, per directed edge in
// the order of graph.edges, what the bound needs.
struct LayerNetwork {
  LayerNetwork(HangarGraph graph, const FleetSearchConfig& config);
  HangarGraph graph;
  std::vector<std::size_t> first;        // per hangar (and one past the last): its first edge's id
  std::vector<int> from, to;             // per edge
  std::vector<bool> usable;              // not removed
  std::vector<double> flight_s;          // the lower-bound flight
  std::vector<double> arrive_potential;  // the charge time from empty to the fullest a drone lands after it, but for what it started with
  std::vector<double> target_potential;  // the charge time from empty to the least target before it
  std::vector<double> target_soc;        // the least target before it (its lower-bound length's)
  // Per hangar, the usable legs that land on it (those whose way back is an edge too), contiguous
  // for the backward search: into[into_first[v] .. into_first[v + 1]).
  std::vector<std::size_t> into_first, into;
};

// The legs of a layer's network by edge, the library asked once per edge by whichever search asks
// first. Safe for concurrent use (searches ahead share it); the library must outlive it.
class NetworkLegs {
 public:
  NetworkLegs(const LayerNetwork& net, LegLibrary& legs, int layer_m);
  const LegResult& leg(std::size_t edge);

 private:
  const LayerNetwork& net_;
  LegLibrary& legs_;
  int layer_m_;
  std::unique_ptr<std::atomic<const LegResult*>[]> by_edge_;
};

// A lower bound of the time from a take-off on a leg (or from standing at a hangar) to landing at the
// goal, by a backward search over the legs (a state is a directed edge) from the goal, resumed on
// demand (Silver's reverse resumable A*). A leg costs its lower-bound flight; between two legs the
// drone stands at least min_stop_s, and charges at least from the fullest it can land after the
// first to the least target the second sets. The fullest landing: the first leg's own target less its drain (at most where the
// policy's target steps up), or, carried from before, the fullest landing after any leg less this
// drain, or what the drone started with less the straight flight from its start.
//
// The backward search is directed at the start by the straight flight from it, so that it settles
// the legs the forward search asks about first, not every leg nearer the goal than the start. That
// heuristic is consistent (a hop is never shorter than straight), so each leg is settled at its exact
// distance, the same as a plain Dijkstra's: the bound does not depend on the order of the questions.
class TimeToGoal {
 public:
  TimeToGoal(const LayerNetwork& net, int start, int goal, const FleetSearchConfig& config);
  ~TimeToGoal();
  TimeToGoal(const TimeToGoal&) = delete;
  TimeToGoal& operator=(const TimeToGoal&) = delete;
  // From the take-off on edge e (an index into net's edges).
  double edge(std::size_t e);
  // From standing at the hangar, charged as it needs (0 at the goal; infinity: the goal is out of reach).
  double node(int hangar);
  // edge(e) if the backward search has settled it already (asking costs nothing then), else nothing.
  std::optional<double> settled(std::size_t e) const {
    const double d = a_->settled[e];
    return d < std::numeric_limits<double>::infinity() ? std::optional<double>(d) : std::nullopt;
  }

  // A search's arrays, kept by its thread for the next search there (sized anew, not allocated anew).
  struct Arrays {
    std::vector<double> settled, best;                                  // per edge
    std::vector<double> node, toward_start, carried_potential, least_target;  // per hangar
    std::vector<std::pair<double, std::size_t>> open;                   // a min-heap (std::push_heap) of (bound, edge)
  };

 private:
  void push(std::size_t e, double d);
  bool step();
  double carried_potential(std::size_t v);

  const LayerNetwork& net_;
  int goal_;
  double min_stop_s_;
  double start_soc_, range_m_;
  Vec2 start_xy_;
  const ChargeProfile& profile_;
  std::unique_ptr<Arrays> a_;
};

}  // namespace hp
