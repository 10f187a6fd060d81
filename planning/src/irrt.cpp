#include "hangarplan/planning/irrt.h"

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/corridor.h"
#include "hangarplan/planning/goal_connection.h"
#include "hangarplan/planning/layer_space.h"
#include "hangarplan/planning/path_shortcut.h"
#include "hangarplan/planning/search_tree.h"

namespace hp {
namespace {

constexpr LatticeIndex kDirections[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
constexpr int kRoot = SearchTree::kRoot;

}  // namespace

Irrt::Irrt(const LayerSpace& space, IrrtParams params)
    : space_(space), params_(params), tree_(std::make_unique<SearchTree>()) {}

Irrt::~Irrt() = default;

void Irrt::clear() { tree_->reset({}, 1.0); }

double Irrt::goal_probability(double rho) const {
  if (rho >= params_.rho_high) return params_.goal_probability_high;
  if (rho >= params_.rho_mid) return params_.goal_probability_mid;
  return params_.goal_probability_low;
}

LegSolution Irrt::solve(const LegQuery& query, const Termination& termination) {
  const Lattice& lattice = space_.lattice();
  const double step = lattice.step_m;
  const double threshold_m = params_.goal_threshold_steps * step;
  const int radius = params_.neighbourhood_steps;
  int padding = params_.padding_steps;
  Corridor corridor = make_corridor(space_, query.start, query.goal, padding);
  const double p_goal = goal_probability(corridor.rho);
  Rng rng(query.seed);
  LegSolution best;
  SearchTree& tree = *tree_;
  // Tree nodes by lattice point; the root is in it only if it is a lattice point itself.
  std::unordered_map<std::int64_t, int> by_key;
  const std::optional<LatticeIndex> root_index = lattice.index_of(query.start);
  auto restart = [&] {
    tree.reset(query.start, 4.0 * step);
    by_key.clear();
    if (root_index) by_key[lattice.key(*root_index)] = kRoot;
  };
  // Tries the direct connection to the goal from node k; on success stores the path.
  auto try_goal = [&](int k) { return connect_to_goal(space_, tree, k, query.goal, threshold_m, best); };


  restart();
  if (query.start == query.goal) {
    best.solved = true;
    best.path = {query.start, query.goal};
    return best;
  }
  if (try_goal(kRoot)) return best;  // the straight segment is optimal

  std::vector<std::pair<double, int>> candidates;
  std::vector<LatticeIndex> node_index{LatticeIndex{}};  // per node; unused for an off-lattice root
  std::size_t it = 0, stalled = 0;
  for (; best.paths_found < params_.paths; ++it, ++stalled) {
    if (termination.should_stop(it, best.stopped_by)) break;
    if (stalled >= params_.widen_after_steps &&
        (corridor.lo.i > 0 || corridor.lo.j > 0 || corridor.hi.i < lattice.nx || corridor.hi.j < lattice.ny)) {
      padding = std::max(1, 2 * padding);
      corridor = make_corridor(space_, query.start, query.goal, padding);
      stalled = 0;
    }
    const Vec2 q_rand = rng.uniform() < p_goal
                            ? query.goal
                            : lattice.point({static_cast<int>(rng.between(corridor.lo.i, corridor.hi.i)),
                                             static_cast<int>(rng.between(corridor.lo.j, corridor.hi.j))});
    const int near = tree.nearest(q_rand);
    const Vec2 near_p = tree.node(near).p;
    const Vec2 d = q_rand - near_p;
    if (d.x == 0.0 && d.y == 0.0) continue;

    // Eight-direction expansion (or the cell corners from an off-lattice root), unit-vector scores.
    LatticeIndex new_index{};
    double best_score = -std::numeric_limits<double>::infinity();
    auto consider = [&](LatticeIndex k) {
      if (!lattice.contains(k)) return;
      const Vec2 v = lattice.point(k) - near_p;
      const double score = dot(d, v) / norm(v);
      if (score > best_score) {
        best_score = score;
        new_index = k;
      }
    };
    if (near != kRoot || root_index) {
      const LatticeIndex n = near == kRoot ? *root_index : node_index[near];
      for (LatticeIndex dir : kDirections) consider({n.i + dir.i, n.j + dir.j});
    } else {
      const LatticeIndex c = lattice.cell_of(near_p);
      for (LatticeIndex corner : {LatticeIndex{c.i + 1, c.j}, LatticeIndex{c.i + 1, c.j + 1},
                                  LatticeIndex{c.i, c.j + 1}, LatticeIndex{c.i, c.j}})
        consider(corner);
    }
    if (best_score == -std::numeric_limits<double>::infinity() || by_key.count(lattice.key(new_index))) continue;
    const Vec2 q_new = lattice.point(new_index);
    if (!space_.segment_free(near_p, q_new)) continue;

    // Candidate parents and rewiring set: tree nodes in the (2r+1)^2 neighbourhood, and the root.
    candidates.clear();
    for (int di = -radius; di <= radius; ++di)
      for (int dj = -radius; dj <= radius; ++dj) {
        const LatticeIndex k{new_index.i + di, new_index.j + dj};
        if ((di == 0 && dj == 0) || !lattice.contains(k)) continue;
        if (auto f = by_key.find(lattice.key(k)); f != by_key.end())
          candidates.push_back({tree.node(f->second).cost + distance(tree.node(f->second).p, q_new), f->second});
      }
    const Vec2 root_p = tree.node(kRoot).p;
    if (!root_index && std::abs(root_p.x - q_new.x) <= radius * step && std::abs(root_p.y - q_new.y) <= radius * step)
      candidates.push_back({distance(root_p, q_new), kRoot});
    std::sort(candidates.begin(), candidates.end());

    int parent = near;
    double cost = tree.node(near).cost + distance(near_p, q_new);
    for (auto [alt, k] : candidates) {
      if (alt >= cost) break;
      if (space_.segment_free(tree.node(k).p, q_new)) {
        parent = k;
        cost = alt;
        break;
      }
    }
    const int added = tree.add(q_new, parent, cost);
    if (static_cast<int>(node_index.size()) <= added) node_index.resize(added + 1);
    node_index[added] = new_index;
    by_key[lattice.key(new_index)] = added;
    stalled = 0;

    for (auto [alt, k] : candidates) {
      if (k == parent || k == kRoot) continue;
      const double through_new = cost + distance(q_new, tree.node(k).p);
      if (through_new < tree.node(k).cost && space_.segment_free(q_new, tree.node(k).p))
        tree.reparent(k, added, through_new);
    }

    if (try_goal(added)) restart();
  }
  best.iterations = it;
  if (best.solved && params_.shortcut) best.path = tighten_path(space_, best.path);
  if (best.solved) best.length_m = polyline_length(best.path);
  return best;
}

}  // namespace hp
