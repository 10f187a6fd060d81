#pragma once
// The tree that the RRT family grows: nodes with parent, cost-to-come and children, so that a
// rewire can carry a cost change down to every descendant. Nodes are also filed in square buckets,
// so that nearest-neighbour and radius queries look at the buckets around the query, not at every
// node (the answers are those of a linear scan: the lowest index among equally near nodes). A
// nearest query that finds nothing in the first rings of fine buckets goes on in buckets
// kCoarseFactor times as wide: a sample kilometres down a long leg's corridor from a small tree
// passes few of those before it meets the tree.

#include <cstdint>
#include <unordered_map>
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

  // bucket_m: side of the square buckets (a few steps of the planner).
  void reset(Vec2 root, double bucket_m);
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

  static constexpr int kCoarseFactor = 16;

 private:
  struct Buckets {
    double side_m = 1.0;
    std::unordered_map<std::int64_t, std::vector<int>> nodes;
    std::int64_t of(double v) const;
    static std::int64_t key(std::int64_t bx, std::int64_t by) { return (bx << 32) ^ (by & 0xffffffff); }
    void file(Vec2 p, int k) { nodes[key(of(p.x), of(p.y))].push_back(k); }
  };
  // Rings of g's buckets round q, best and best_d2 updated; true once they are the answer, false when
  // more than max_lookups buckets would be looked up.
  bool ring_search(const Buckets& g, Vec2 q, std::size_t max_lookups, int& best, double& best_d2) const;

  std::vector<Node> nodes_;
  Buckets fine_, coarse_;
};

}  // namespace hp
