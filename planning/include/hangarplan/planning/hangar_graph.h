#pragma once
// The hangar network: hangars are vertices, and two hangars are joined when their straight-line
// distance is within the charging range d_charge. An edge's cost starts as that distance and can be
// replaced by a measured (fine-planned) length, or removed when the leg cannot be flown.

#include <optional>
#include <string>
#include <vector>

#include "hangarplan/geometry/vec.h"

namespace hp {

struct Hangar {
  std::string id;
  Vec3 position_m;  // pad position; z is the pad height above the ground datum
  int pads = 1;     // charging pads: how many drones it holds at once
  Vec2 xy() const { return {position_m.x, position_m.y}; }
};

class HangarGraph {
 public:
  struct Edge {
    int to = 0;
    double cost_m = 0.0;
    bool removed = false;
  };

  HangarGraph(const std::vector<Hangar>& hangars, double charge_range_m);

  int size() const { return static_cast<int>(hangars_.size()); }
  const Hangar& hangar(int k) const { return hangars_[k]; }
  const std::vector<Edge>& edges(int k) const { return adjacency_[k]; }
  double straight_m(int a, int b) const { return distance(hangars_[a].xy(), hangars_[b].xy()); }
  double charge_range_m() const { return charge_range_m_; }

  void set_cost(int from, int to, double cost_m);
  void remove_edge(int from, int to);
  // The same for the k-th edge of `from` (in the order of edges(from)), without looking for it.
  void set_cost_at(int from, std::size_t k, double cost_m);
  void remove_edge_at(int from, std::size_t k);
  // Hangars reachable from `from` over present edges.
  std::vector<bool> reachable_from(int from) const;

 private:
  Edge* find(int from, int to);
  std::vector<Hangar> hangars_;
  double charge_range_m_;
  std::vector<std::vector<Edge>> adjacency_;
};

// A* with f = g + h, h the straight-line distance to the goal (admissible: every edge cost is at least
// the straight distance). Returns the hangar indices from start to goal, or nothing if unreachable.
// Ties are broken by the smaller f, then the larger g, then the smaller index, so results are stable.
std::optional<std::vector<int>> hangar_astar(const HangarGraph& graph, int start, int goal);

}  // namespace hp
