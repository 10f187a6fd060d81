#pragma once
// The hangar route pipeline of one mission at one layer: A* over the hangar graph gives the hangar
// sequence, the local planner fine-plans every consecutive pair, and every leg is checked against
// the range. A leg that is longer than the range, or has no path, goes back into the graph with its
// measured cost (removed, since it cannot be flown) and the sequence is planned again, a bounded
// number of times. Legs come from the world's LegLibrary, planned once per (layer, from, to) and seeded
// from those alone, so the same leg is the same path in every mission and the result does not depend
// on mission order.

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "hangarplan/planning/hangar_graph.h"
#include "hangarplan/planning/layer_space.h"
#include "hangarplan/planning/local_planner.h"

namespace hp {

struct MissionRequest {
  std::string id;
  int start = 0;  // hangar index
  int goal = 0;
  int layer_m = 30;
};

// The world's own verdict on a flown leg (grid: the exact cell rule; mesh: FCL and the triangles).
struct LegCheck {
  bool collision_free = false;
  std::string checker;                    // which tests were run
  std::string problem;                    // where it collides, if it does
  std::optional<double> min_clearance_m;  // mesh mode: distance to the nearest triangle
};

using LegChecker = std::function<LegCheck(const std::vector<Vec3>& waypoints_m)>;

struct PlannedLeg {
  int from = 0;
  int to = 0;
  std::string planner;
  std::vector<Vec3> waypoints_m;  // take-off, the horizontal path at the layer, landing
  double length_m = 0.0;          // 3-D length of waypoints_m
  std::size_t iterations = 0;
  StopReason stopped_by = StopReason::completed;  // its own rule, or the limit that ended it
  LegCheck check;
  bool within_range = false;  // set by the pipeline's re-check of the length against the range
};

struct MissionPlan {
  std::string id;
  int layer_m = 0;
  std::vector<int> hangar_sequence;
  double coarse_length_m = 0.0;  // straight hangar-to-hangar length of the sequence
  std::vector<PlannedLeg> legs;
  int replans = 0;
};

// Either a plan, or why there is none (naming the mission and the hangars involved).
struct MissionOutcome {
  std::optional<MissionPlan> plan;
  std::string failure;
};

struct MissionPlannerConfig {
  double max_leg_m = 24000.0;  // the longest leg a drone can fly (d_max, less any reserve)
  int max_replans = 20;
};

using PlannerFactory = std::function<std::unique_ptr<LocalPlanner>(const LayerSpace&)>;
class LegLibrary;

// Safe to call from one thread at a time; the legs it asks the library for may be shared with others.
class MissionPlanner {
 public:
  // Every leg comes from `legs` (leg_library.h), which has passed the world's check; a leg that fails
  // it, has no path or is over range counts as unflyable (its edge is dropped and the sequence re-planned).
  MissionPlanner(const HangarGraph& graph, LegLibrary& legs, MissionPlannerConfig config);

  // The hangar sequence on straight-line costs (the coarse plan), or nothing if unreachable.
  std::optional<std::vector<int>> coarse_sequence(int start, int goal) const;
  MissionOutcome plan(const MissionRequest& request);

  const HangarGraph& graph() const { return graph_; }
  // The hangar graph at a layer, before any fine planning: every edge costed at its lower bound
  // (straight plus the climbs to the layer and descents from it), and edges whose lower bound alone
  // is over the range dropped. Built once per layer; safe to call from several threads.
  const HangarGraph& layer_graph(int layer_m) const;
  // A leg's lower bound at a layer: straight, with the climb to the layer and the descent from it.
  double leg_lower_bound_m(int layer_m, int from, int to) const;
  double max_leg_m() const { return config_.max_leg_m; }
  // Why no chain of hangars joins start to goal in the graph.
  std::string unreachable_reason(const HangarGraph& graph, int start, int goal) const;

 private:
  const HangarGraph& graph_;
  LegLibrary& legs_;
  MissionPlannerConfig config_;
  mutable std::mutex layer_graphs_mutex_;
  mutable std::map<int, HangarGraph> layer_graphs_;  // node-based: references stay valid
};

}  // namespace hp
