#include "hangarplan/planning/rrt.h"

#include <algorithm>
#include <cmath>

#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/corridor.h"
#include "hangarplan/planning/goal_connection.h"
#include "hangarplan/planning/layer_space.h"
#include "hangarplan/planning/search_tree.h"

namespace hp {

Rrt::Rrt(const LayerSpace& space, bool star, RrtParams params) : space_(space), star_(star), params_(params) {}

LegSolution Rrt::solve(const LegQuery& query, const Termination& termination) {
  const double step_m = space_.lattice().step_m;
  const double max_step = params_.step_steps * step_m;
  const double threshold_m = params_.goal_threshold_steps * step_m;
  const Corridor corridor = make_corridor(space_, query.start, query.goal, params_.padding_steps);
  const double area_free = corridor.rect.width() * corridor.rect.height() * (1.0 - corridor.rho);
  const double gamma = params_.gamma_factor * 2.0 * std::sqrt(1.5 * area_free / M_PI);
  Rng rng(query.seed);
  LegSolution best;
  SearchTree tree;
  tree.reset(query.start, 2.0 * max_step);

  auto try_goal = [&](int k) { return connect_to_goal(space_, tree, k, query.goal, threshold_m, best); };

  if (try_goal(SearchTree::kRoot)) return best;

  std::size_t it = 0;
  for (; best.paths_found < params_.paths; ++it) {
    if (termination.should_stop(it, best.stopped_by)) break;
    const Vec2 q_rand = rng.uniform() < params_.goal_bias
                            ? query.goal
                            : Vec2{corridor.rect.min.x + rng.uniform() * corridor.rect.width(),
                                   corridor.rect.min.y + rng.uniform() * corridor.rect.height()};
    const int near = tree.nearest(q_rand);
    const Vec2 near_p = tree.node(near).p;
    const double d = distance(near_p, q_rand);
    if (d == 0.0) continue;
    const Vec2 q_new = d <= max_step ? q_rand : near_p + (max_step / d) * (q_rand - near_p);
    if (!space_.segment_free(near_p, q_new)) continue;

    int parent = near;
    double cost = tree.node(near).cost + distance(near_p, q_new);
    std::vector<int> ball;
    if (star_) {
      const double n = tree.size() + 1.0;
      const double r = std::min(gamma * std::sqrt(std::log(n) / n), params_.rewire_max_steps * step_m);
      ball = tree.within(q_new, r);
      for (int k : ball) {
        const double alt = tree.node(k).cost + distance(tree.node(k).p, q_new);
        if (alt < cost && space_.segment_free(tree.node(k).p, q_new)) {
          parent = k;
          cost = alt;
        }
      }
    }
    const int added = tree.add(q_new, parent, cost);
    for (int k : ball) {
      if (k == parent || k == SearchTree::kRoot) continue;
      const double through_new = cost + distance(q_new, tree.node(k).p);
      if (through_new < tree.node(k).cost && space_.segment_free(q_new, tree.node(k).p)) tree.reparent(k, added, through_new);
    }
    if (try_goal(added)) tree.reset(query.start, 2.0 * max_step);
  }
  best.iterations = it;
  if (best.solved) best.length_m = polyline_length(best.path);
  return best;
}

}  // namespace hp
