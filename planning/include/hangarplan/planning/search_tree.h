#pragma once
// The tree that the RRT family grows: nodes with parent, cost-to-come and children, so that a
// rewire can carry a cost change down to every descendant.

#include <vector>

#include "hangarplan/geometry/vec.h"

namespace hp {

class SearchTree {
 public:
  static constexpr int kRoot = 0;
  static constexpr int kNone = -1;

  struct Node {
    Vec2 p;
    int parent = kNone;
    double cost = 0.0;
    std::vector<int> children;
  };

  void reset(Vec2 root);
  int add(Vec2 p, int parent, double cost);
  int size() const { return static_cast<int>(nodes_.size()); }
  const Node& node(int k) const { return nodes_[k]; }
  // The node nearest to q (the lowest index on ties).
  int nearest(Vec2 q) const;
  // Nodes within radius of q, in index order.
  std::vector<int> within(Vec2 q, double radius) const;
  // Moves child under new_parent at new_cost and shifts every descendant's cost by the same change.
  void reparent(int child, int new_parent, double new_cost);
  std::vector<Vec2> path_to(int k) const;

 private:
  std::vector<Node> nodes_;
};

}  // namespace hp
