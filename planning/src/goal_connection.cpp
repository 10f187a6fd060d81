#include "hangarplan/planning/goal_connection.h"

namespace hp {

bool connect_to_goal(const LayerSpace& space, const SearchTree& tree, int k, Vec2 goal, double threshold_m, LegSolution& best) {
  const Vec2 p = tree.node(k).p;
  if (distance(p, goal) > threshold_m || !space.segment_free(p, goal)) return false;
  const double length = tree.node(k).cost + distance(p, goal);
  ++best.paths_found;
  if (!best.solved || length < best.length_m) {
    best.solved = true;
    best.length_m = length;
    best.path = tree.path_to(k);
    best.path.push_back(goal);
  }
  return true;
}

}  // namespace hp
