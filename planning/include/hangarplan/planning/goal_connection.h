#pragma once
// The goal check shared by the RRT family (DESIGN.md item 9): within threshold_m of the goal, try the
// direct segment; on success the path through the tree is a candidate, and the shortest one is kept.

#include "hangarplan/planning/layer_space.h"
#include "hangarplan/planning/local_planner.h"
#include "hangarplan/planning/search_tree.h"

namespace hp {

// Returns whether node k connected to the goal (best.paths_found counts every connection).
bool connect_to_goal(const LayerSpace& space, const SearchTree& tree, int k, Vec2 goal, double threshold_m, LegSolution& best);

}  // namespace hp
