#pragma once
// The tree that the RRT family grows: nodes with parent, cost-to-come and children, so that a
// rewire can carry a cost change down to every descendant. Nodes are also filed in square buckets,
// so that nearest-neighbour and radius queries look at the buckets around the query, not at every
// node (the answers are those of a linear scan: the lowest index among equally near nodes). A
// nearest query that finds nothing in the first rings of fine buckets goes on in buckets
// kCoarseFactor times as wide: a sample kilometres down a long leg's corridor from a small tree
// passes few of those before it meets the tree.

#include <cstdint>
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
  // The node lists of the occupied buckets by key, in an open-addressing table (linear probing, at
  // most half full): a lookup is a multiply and a probe or two, where a node-based hash map followed a
  // pointer per bucket (a fifth of a long leg's planning time). Cleared lists keep their memory.
  class BucketTable {
   public:
    const std::vector<int>* find(std::int64_t key) const;
    void add(std::int64_t key, int node);
    void clear();

   private:
    std::size_t home(std::int64_t key) const;
    void grow();
    std::vector<std::int64_t> keys_;
    std::vector<int> list_of_;  // per slot: its list in lists_, -1 when the slot is free
    std::vector<std::vector<int>> lists_;
    std::size_t used_ = 0;  // lists_[0, used_) are in use
    int bits_ = 0;
  };
  struct Buckets {
    double side_m = 1.0;
    BucketTable nodes;
    std::int64_t of(double v) const;
    static std::int64_t key(std::int64_t bx, std::int64_t by) { return (bx << 32) ^ (by & 0xffffffff); }
    void file(Vec2 p, int k) { nodes.add(key(of(p.x), of(p.y)), k); }
  };
  // Rings of g's buckets round q, best and best_d2 updated; true once they are the answer, false when
  // more than max_lookups buckets would be looked up.
  bool ring_search(const Buckets& g, Vec2 q, std::size_t max_lookups, int& best, double& best_d2) const;

  std::vector<Node> nodes_;
  Buckets fine_, coarse_;
};

}  // namespace hp
