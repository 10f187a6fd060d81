#include "hangarplan/planning/search_tree.h"

#include <algorithm>
#include <limits>

namespace hp {

void SearchTree::reset(Vec2 root) {
  nodes_.clear();
  nodes_.push_back({root, kNone, 0.0, {}});
}

int SearchTree::add(Vec2 p, int parent, double cost) {
  const int k = size();
  nodes_.push_back({p, parent, cost, {}});
  nodes_[parent].children.push_back(k);
  return k;
}

int SearchTree::nearest(Vec2 q) const {
  int best = kRoot;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < size(); ++k) {
    const Vec2 d = nodes_[k].p - q;
    const double d2 = dot(d, d);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = k;
    }
  }
  return best;
}

std::vector<int> SearchTree::within(Vec2 q, double radius) const {
  std::vector<int> out;
  const double r2 = radius * radius;
  for (int k = 0; k < size(); ++k) {
    const Vec2 d = nodes_[k].p - q;
    if (dot(d, d) <= r2) out.push_back(k);
  }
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
