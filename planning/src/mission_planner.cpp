#include "hangarplan/planning/mission_planner.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hangarplan/planning/leg_library.h"

namespace hp {
namespace {

std::string metres(double m) { return std::to_string(static_cast<long long>(std::llround(m))) + " m"; }

}  // namespace

MissionPlanner::MissionPlanner(const HangarGraph& graph, LegLibrary& legs, MissionPlannerConfig config)
    : graph_(graph), legs_(legs), config_(config) {}

std::optional<std::vector<int>> MissionPlanner::coarse_sequence(int start, int goal) const {
  return hangar_astar(graph_, start, goal);
}

double MissionPlanner::leg_lower_bound_m(int layer_m, int from, int to) const {
  return graph_.straight_m(from, to) + std::fabs(layer_m - graph_.hangar(from).position_m.z) + std::fabs(layer_m - graph_.hangar(to).position_m.z);
}

const HangarGraph& MissionPlanner::layer_graph(int layer_m) const {
  std::lock_guard lock(layer_graphs_mutex_);
  if (const auto it = layer_graphs_.find(layer_m); it != layer_graphs_.end()) return it->second;
  HangarGraph graph = graph_;
  for (int a = 0; a < graph.size(); ++a)
    for (std::size_t k = 0; k < graph.edges(a).size(); ++k) {
      // Every leg climbs from its pad to the layer and descends onto the next: that vertical part is
      // known before any fine planning, so it goes into the edge costs (still a lower bound of the
      // leg), and an edge that cannot be flown even straight is dropped at once.
      const double lower_bound = leg_lower_bound_m(layer_m, a, graph.edges(a)[k].to);
      if (lower_bound > config_.max_leg_m) graph.remove_edge_at(a, k);
      else graph.set_cost_at(a, k, lower_bound);
    }
  return layer_graphs_.emplace(layer_m, std::move(graph)).first->second;
}

std::string MissionPlanner::unreachable_reason(const HangarGraph& graph, int start, int goal) const {
  const std::vector<bool> reach = graph.reachable_from(start);
  int closest = start;
  for (int k = 0; k < graph.size(); ++k)
    if (reach[k] && graph.straight_m(k, goal) < graph.straight_m(closest, goal)) closest = k;
  std::ostringstream out;
  out << "no chain of hangars with hops of at most " << metres(graph.charge_range_m()) << " joins " << graph.hangar(start).id << " to "
      << graph.hangar(goal).id << "; the hangar nearest to " << graph.hangar(goal).id << " that " << graph.hangar(start).id
      << " can reach is " << graph.hangar(closest).id << ", " << metres(graph.straight_m(closest, goal)) << " away";
  return out.str();
}

MissionOutcome MissionPlanner::plan(const MissionRequest& request) {
  MissionOutcome outcome;
  const std::string who = "mission " + request.id + ": ";
  if (!legs_.has_layer(request.layer_m)) {
    outcome.failure = who + "no layer at " + std::to_string(request.layer_m) + " m";
    return outcome;
  }
  HangarGraph graph = layer_graph(request.layer_m);  // this mission's measured costs stay its own
  std::vector<std::string> dropped;
  for (int attempt = 0; attempt <= config_.max_replans; ++attempt) {
    const auto sequence = hangar_astar(graph, request.start, request.goal);
    if (!sequence) {
      outcome.failure = who + unreachable_reason(graph, request.start, request.goal);
      if (!dropped.empty()) {
        outcome.failure += " after dropping legs that cannot be flown:";
        for (const auto& d : dropped) outcome.failure += " " + d + ";";
        outcome.failure.pop_back();
      }
      return outcome;
    }
    MissionPlan plan{request.id, request.layer_m, *sequence, 0.0, {}, attempt};
    bool feasible = true;
    for (std::size_t k = 0; k + 1 < sequence->size(); ++k) {
      const int from = (*sequence)[k];
      const int to = (*sequence)[k + 1];
      plan.coarse_length_m += graph.straight_m(from, to);
      const LegResult& leg = legs_.leg(request.layer_m, from, to);
      if (!leg.ok()) {
        graph.remove_edge(from, to);
        dropped.push_back(leg_problem(leg, graph.hangar(from).id, graph.hangar(to).id, request.layer_m, legs_.config().max_leg_m));
        feasible = false;
      } else {
        graph.set_cost(from, to, leg.leg->length_m);
        plan.legs.push_back(*leg.leg);
      }
    }
    if (feasible) {
      outcome.plan = std::move(plan);
      return outcome;
    }
  }
  outcome.failure = who + "still no feasible hangar sequence after " + std::to_string(config_.max_replans) +
                    " re-plans";
  return outcome;
}

}  // namespace hp
