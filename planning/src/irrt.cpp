#include "hangarplan/planning/irrt.h"

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/layer_space.h"

namespace hp {
namespace {

constexpr LatticeIndex kDirections[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
constexpr int kRoot = 0;
constexpr int kNone = -1;

}  // namespace

double polyline_length(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) length += distance(path[k - 1], path[k]);
  return length;
}

struct Irrt::Tree {
  struct Node {
    Vec2 p;
    bool on_lattice = false;
    LatticeIndex index;
    int parent = kNone;
    double cost = 0.0;
    std::vector<int> children;
  };
  std::vector<Node> nodes;
  std::unordered_map<std::int64_t, int> by_key;

  void reset(const Lattice& lattice, Vec2 root) {
    nodes.clear();
    by_key.clear();
    Node n;
    n.p = root;
    if (auto k = lattice.index_of(root)) {
      n.on_lattice = true;
      n.index = *k;
      by_key[lattice.key(*k)] = kRoot;
    }
    nodes.push_back(std::move(n));
  }

  int nearest(Vec2 q) const {
    int best = kRoot;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < static_cast<int>(nodes.size()); ++k) {
      const Vec2 d = nodes[k].p - q;
      const double d2 = dot(d, d);
      if (d2 < best_d2) {
        best_d2 = d2;
        best = k;
      }
    }
    return best;
  }

  void reparent(int child, int new_parent, double new_cost) {
    auto& siblings = nodes[nodes[child].parent].children;
    siblings.erase(std::find(siblings.begin(), siblings.end(), child));
    nodes[child].parent = new_parent;
    nodes[new_parent].children.push_back(child);
    // Propagate the cost change to every descendant.
    const double delta = new_cost - nodes[child].cost;
    std::vector<int> stack{child};
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      nodes[k].cost += delta;
      for (int c : nodes[k].children) stack.push_back(c);
    }
  }

  std::vector<Vec2> path_to(int k) const {
    std::vector<Vec2> path;
    for (; k != kNone; k = nodes[k].parent) path.push_back(nodes[k].p);
    std::reverse(path.begin(), path.end());
    return path;
  }
};

Irrt::Irrt(const LayerSpace& space, IrrtParams params)
    : space_(space), params_(params), tree_(std::make_unique<Tree>()) {}

Irrt::~Irrt() = default;

void Irrt::clear() { tree_->reset(space_.lattice(), {}); }

double Irrt::goal_probability(double rho) const {
  if (rho >= params_.rho_high) return params_.goal_probability_high;
  if (rho >= params_.rho_mid) return params_.goal_probability_mid;
  return params_.goal_probability_low;
}

LegSolution Irrt::solve(const LegQuery& query, const Termination& termination) {
  const Lattice& lattice = space_.lattice();
  const double step = lattice.step_m;
  Rng rng(query.seed);
  LegSolution best;

  const Rect corridor = bounding_rect(query.start, query.goal);
  const double p_goal = goal_probability(space_.blocked_ratio(corridor));
  // Sampling range in lattice indices: the corridor padded, clamped to the lattice.
  const LatticeIndex lo = lattice.cell_of(corridor.min);
  const LatticeIndex hi = lattice.cell_of(corridor.max);
  const int i_lo = std::max(0, lo.i - params_.padding_steps);
  const int j_lo = std::max(0, lo.j - params_.padding_steps);
  const int i_hi = std::min(lattice.nx, hi.i + 1 + params_.padding_steps);
  const int j_hi = std::min(lattice.ny, hi.j + 1 + params_.padding_steps);

  const double threshold_m = params_.goal_threshold_steps * step;
  const int radius = params_.neighbourhood_steps;
  Tree& tree = *tree_;

  // Tries the direct connection to the goal from node k; on success stores the path.
  auto try_goal = [&](int k) {
    const Vec2 p = tree.nodes[k].p;
    if (distance(p, query.goal) > threshold_m || !space_.segment_free(p, query.goal)) return false;
    const double length = tree.nodes[k].cost + distance(p, query.goal);
    ++best.paths_found;
    if (!best.solved || length < best.length_m) {
      best.solved = true;
      best.length_m = length;
      best.path = tree.path_to(k);
      best.path.push_back(query.goal);
    }
    return true;
  };

  tree.reset(lattice, query.start);
  if (query.start == query.goal) {
    best.solved = true;
    best.path = {query.start, query.goal};
    return best;
  }
  if (try_goal(kRoot)) return best;  // the straight segment is optimal

  std::vector<std::pair<double, int>> candidates;
  std::size_t it = 0;
  for (; best.paths_found < params_.paths; ++it) {
    if (termination.out_of_iterations(it)) break;
    if ((it & 255) == 0 && termination.out_of_time()) {
      best.stopped_by_time = true;
      break;
    }
    const Vec2 q_rand = rng.uniform() < p_goal
                            ? query.goal
                            : lattice.point({static_cast<int>(rng.between(i_lo, i_hi)),
                                             static_cast<int>(rng.between(j_lo, j_hi))});
    const int near = tree.nearest(q_rand);
    const Tree::Node& n = tree.nodes[near];
    const Vec2 d = q_rand - n.p;
    if (d.x == 0.0 && d.y == 0.0) continue;

    // Eight-direction expansion (or the cell corners from an off-lattice root), unit-vector scores.
    LatticeIndex new_index{};
    double best_score = -std::numeric_limits<double>::infinity();
    bool found = false;
    auto consider = [&](LatticeIndex k) {
      if (!lattice.contains(k)) return;
      const Vec2 v = lattice.point(k) - n.p;
      const double score = dot(d, v) / norm(v);
      if (score > best_score) {
        best_score = score;
        new_index = k;
        found = true;
      }
    };
    if (n.on_lattice) {
      for (LatticeIndex dir : kDirections) consider({n.index.i + dir.i, n.index.j + dir.j});
    } else {
      const LatticeIndex c = lattice.cell_of(n.p);
      for (LatticeIndex corner : {LatticeIndex{c.i + 1, c.j}, LatticeIndex{c.i + 1, c.j + 1},
                                  LatticeIndex{c.i, c.j + 1}, LatticeIndex{c.i, c.j}})
        consider(corner);
    }
    if (!found || tree.by_key.count(lattice.key(new_index))) continue;
    const Vec2 q_new = lattice.point(new_index);
    if (!space_.segment_free(n.p, q_new)) continue;

    // Candidate parents and rewiring set: tree nodes in the (2r+1)^2 neighbourhood, and the root.
    candidates.clear();
    for (int di = -radius; di <= radius; ++di)
      for (int dj = -radius; dj <= radius; ++dj) {
        const LatticeIndex k{new_index.i + di, new_index.j + dj};
        if ((di == 0 && dj == 0) || !lattice.contains(k)) continue;
        if (auto f = tree.by_key.find(lattice.key(k)); f != tree.by_key.end())
          candidates.push_back({tree.nodes[f->second].cost + distance(tree.nodes[f->second].p, q_new), f->second});
      }
    const Tree::Node& root = tree.nodes[kRoot];
    if (!root.on_lattice && std::abs(root.p.x - q_new.x) <= radius * step &&
        std::abs(root.p.y - q_new.y) <= radius * step)
      candidates.push_back({distance(root.p, q_new), kRoot});
    std::sort(candidates.begin(), candidates.end());

    int parent = near;
    double cost = n.cost + distance(n.p, q_new);
    for (auto [alt, k] : candidates) {
      if (alt >= cost) break;
      if (space_.segment_free(tree.nodes[k].p, q_new)) {
        parent = k;
        cost = alt;
        break;
      }
    }
    const int added = static_cast<int>(tree.nodes.size());
    tree.nodes.push_back({q_new, true, new_index, parent, cost, {}});
    tree.nodes[parent].children.push_back(added);
    tree.by_key[lattice.key(new_index)] = added;

    for (auto [alt, k] : candidates) {
      if (k == parent || k == kRoot) continue;
      const double through_new = cost + distance(q_new, tree.nodes[k].p);
      if (through_new < tree.nodes[k].cost && space_.segment_free(q_new, tree.nodes[k].p))
        tree.reparent(k, added, through_new);
    }

    if (try_goal(added)) tree.reset(lattice, query.start);
  }
  best.iterations = it;
  if (best.solved) best.length_m = polyline_length(best.path);
  return best;
}

}  // namespace hp
