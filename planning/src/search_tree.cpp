#include "hangarplan/planning/search_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hp {

std::size_t SearchTree::BucketTable::home(std::int64_t key) const {
  return static_cast<std::size_t>((static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ull) >> (64 - bits_));
}

const std::vector<int>* SearchTree::BucketTable::find(std::int64_t key) const {
  if (used_ == 0) return nullptr;
  const std::size_t mask = keys_.size() - 1;
  for (std::size_t i = home(key);; i = (i + 1) & mask) {
    if (list_of_[i] < 0) return nullptr;
    if (keys_[i] == key) return &lists_[static_cast<std::size_t>(list_of_[i])];
  }
}

void SearchTree::BucketTable::add(std::int64_t key, int node) {
  if (2 * (used_ + 1) > keys_.size()) grow();
  const std::size_t mask = keys_.size() - 1;
  std::size_t i = home(key);
  for (; list_of_[i] >= 0; i = (i + 1) & mask)
    if (keys_[i] == key) {
      lists_[static_cast<std::size_t>(list_of_[i])].push_back(node);
      return;
    }
  keys_[i] = key;
  list_of_[i] = static_cast<int>(used_);
  if (lists_.size() <= used_) lists_.emplace_back();
  lists_[used_++].push_back(node);
}

void SearchTree::BucketTable::grow() {
  const std::vector<std::int64_t> keys = std::move(keys_);
  const std::vector<int> list_of = std::move(list_of_);
  bits_ = std::max(bits_ + 1, 6);
  keys_.assign(std::size_t{1} << bits_, 0);
  list_of_.assign(keys_.size(), -1);
  const std::size_t mask = keys_.size() - 1;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (list_of[k] < 0) continue;
    std::size_t i = home(keys[k]);
    while (list_of_[i] >= 0) i = (i + 1) & mask;
    keys_[i] = keys[k];
    list_of_[i] = list_of[k];
  }
}

void SearchTree::BucketTable::clear() {
  std::fill(list_of_.begin(), list_of_.end(), -1);
  for (std::size_t k = 0; k < used_; ++k) lists_[k].clear();
  used_ = 0;
}

std::int64_t SearchTree::Buckets::of(double v) const { return static_cast<std::int64_t>(std::floor(v / side_m)); }

void SearchTree::reset(Vec2 root, double bucket_m) {
  nodes_.clear();
  fine_.nodes.clear();
  coarse_.nodes.clear();
  fine_.side_m = bucket_m > 0.0 ? bucket_m : 1.0;
  coarse_.side_m = kCoarseFactor * fine_.side_m;
  nodes_.push_back({root, kNone, 0.0, {}});
  fine_.file(root, kRoot);
  coarse_.file(root, kRoot);
}

int SearchTree::add(Vec2 p, int parent, double cost) {
  const int k = size();
  nodes_.push_back({p, parent, cost, {}});
  nodes_[parent].children.push_back(k);
  fine_.file(p, k);
  coarse_.file(p, k);
  return k;
}

bool SearchTree::ring_search(const Buckets& g, Vec2 q, std::size_t max_lookups, int& best, double& best_d2) const {
  const std::int64_t bx = g.of(q.x), by = g.of(q.y);
  std::size_t seen = 0, lookups = 0;
  auto visit = [&](std::int64_t x, std::int64_t y) {
    const std::vector<int>* bucket = g.nodes.find(Buckets::key(x, y));
    if (!bucket) return;
    seen += bucket->size();
    for (int k : *bucket) {
      const Vec2 d = nodes_[k].p - q;
      const double d2 = dot(d, d);
      if (d2 < best_d2 || (d2 == best_d2 && k < best)) {
        best_d2 = d2;
        best = k;
      }
    }
  };
  // A node in ring r + 1 is at least r buckets away.
  for (std::int64_t r = 0;; ++r) {
    lookups += r == 0 ? 1 : static_cast<std::size_t>(8 * r);
    if (lookups > max_lookups) return false;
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
    const double reach = static_cast<double>(r) * g.side_m;
    if (seen == nodes_.size() || (best_d2 < std::numeric_limits<double>::infinity() && best_d2 < reach * reach)) return true;
  }
}

int SearchTree::nearest(Vec2 q) const {
  // The fine rings first, then the coarse ones (what the fine ones found stays a candidate); once
  // the rings would cost more than a look at every node (a bucket's hash lookup costs about
  // kLookupCost distances), every node is scanned instead, with the same answer.
  constexpr std::size_t kLookupCost = 8, kFineLookups = 49;  // rings 0 to 3
  const std::size_t budget = (nodes_.size() + 64) / kLookupCost;
  int best = kRoot;
  double best_d2 = std::numeric_limits<double>::infinity();
  if (ring_search(fine_, q, std::min(kFineLookups, budget), best, best_d2)) return best;
  if (ring_search(coarse_, q, budget, best, best_d2)) return best;
  best = kRoot;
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

std::vector<int> SearchTree::within(Vec2 q, double radius) const {
  std::vector<int> out;
  const double r2 = radius * radius;
  for (std::int64_t y = fine_.of(q.y - radius); y <= fine_.of(q.y + radius); ++y)
    for (std::int64_t x = fine_.of(q.x - radius); x <= fine_.of(q.x + radius); ++x) {
      const std::vector<int>* bucket = fine_.nodes.find(Buckets::key(x, y));
      if (!bucket) continue;
      for (int k : *bucket) {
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
