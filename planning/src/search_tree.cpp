#include "hangarplan/planning/search_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hp {

std::int64_t SearchTree::bucket_of(double v) const { return static_cast<std::int64_t>(std::floor(v / bucket_m_)); }

void SearchTree::reset(Vec2 root, double bucket_m) {
  nodes_.clear();
  buckets_.clear();
  bucket_m_ = bucket_m > 0.0 ? bucket_m : 1.0;
  nodes_.push_back({root, kNone, 0.0, {}});
  buckets_[bucket_key(bucket_of(root.x), bucket_of(root.y))].push_back(kRoot);
}

int SearchTree::add(Vec2 p, int parent, double cost) {
  const int k = size();
  nodes_.push_back({p, parent, cost, {}});
  nodes_[parent].children.push_back(k);
  buckets_[bucket_key(bucket_of(p.x), bucket_of(p.y))].push_back(k);
  return k;
}

int SearchTree::nearest(Vec2 q) const {
  int best = kRoot;
  double best_d2 = std::numeric_limits<double>::infinity();
  const std::int64_t bx = bucket_of(q.x), by = bucket_of(q.y);
  std::size_t seen = 0;
  auto visit = [&](std::int64_t x, std::int64_t y) {
    auto f = buckets_.find(bucket_key(x, y));
    if (f == buckets_.end()) return;
    seen += f->second.size();
    for (int k : f->second) {
      const Vec2 d = nodes_[k].p - q;
      const double d2 = dot(d, d);
      if (d2 < best_d2 || (d2 == best_d2 && k < best)) {
        best_d2 = d2;
        best = k;
      }
    }
  };
  // Rings of buckets around q's own; a node in ring r + 1 is at least r buckets away. Far from a
  // small tree (a sample kilometres down a long leg's corridor) the rings would pass many empty
  // buckets: once they have cost more than a look at every node (a bucket's hash lookup costs
  // about kLookupCost distances), all nodes are scanned instead, with the same answer (the lowest
  // index on ties).
  constexpr std::size_t kLookupCost = 8;
  std::size_t lookups = 0;
  for (std::int64_t r = 0;; ++r) {
    lookups += r == 0 ? 1 : static_cast<std::size_t>(8 * r);
    if (kLookupCost * lookups > nodes_.size() + 64) {
      best_d2 = std::numeric_limits<double>::infinity();
      for (int k = 0; k < size(); ++k) {
        const Vec2 d = nodes_[k].p - q;
        if (const double d2 = dot(d, d); d2 < best_d2) {
          best_d2 = d2;
          best = k;
        }
      }
      return best;
    }
    if (r == 0) {
      visit(bx, by);
    } else {
      for (std::int64_t i = -r; i <= r; ++i) {
        visit(bx + i, by - r);
        visit(bx + i, by + r);
      }
      for (std::int64_t j = -r + 1; j <= r - 1; ++j) {
        visit(bx - r, by + j);
        visit(bx + r, by + j);
      }
    }
    const double reach = static_cast<double>(r) * bucket_m_;
    if (seen == nodes_.size() || (best_d2 < std::numeric_limits<double>::infinity() && best_d2 < reach * reach)) break;
  }
  return best;
}

std::vector<int> SearchTree::within(Vec2 q, double radius) const {
  std::vector<int> out;
  const double r2 = radius * radius;
  for (std::int64_t y = bucket_of(q.y - radius); y <= bucket_of(q.y + radius); ++y)
    for (std::int64_t x = bucket_of(q.x - radius); x <= bucket_of(q.x + radius); ++x) {
      auto f = buckets_.find(bucket_key(x, y));
      if (f == buckets_.end()) continue;
      for (int k : f->second) {
        const Vec2 d = nodes_[k].p - q;
        if (dot(d, d) <= r2) out.push_back(k);
      }
    }
  std::sort(out.begin(), out.end());
  return out;
}

void SearchTree::reparent(int child, int new_parent, double new_cost) {
  auto& siblings = nodes_[nodes_[child].parent].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), child));
  nodes_[child].parent = new_parent;
  nodes_[new_parent].children.push_back(child);
  const double delta = new_cost - nodes_[child].cost;
  std::vector<int> stack{child};
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    nodes_[k].cost += delta;
    for (int c : nodes_[k].children) stack.push_back(c);
  }
}

std::vector<Vec2> SearchTree::path_to(int k) const {
  std::vector<Vec2> path;
  for (; k != kNone; k = nodes_[k].parent) path.push_back(nodes_[k].p);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace hp
