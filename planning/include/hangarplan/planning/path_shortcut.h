#pragma once
// Shortcutting, an extra step after a sampling planner (not part of the paper's IRRT): from each
// waypoint, jump to the farthest later waypoint that it sees directly. The result is never longer
// (triangle inequality) and every new segment is checked with the space's own test.

#include <vector>

#include "hangarplan/planning/layer_space.h"

namespace hp {

std::vector<Vec2> shortcut_path(const LayerSpace& space, const std::vector<Vec2>& path);

}  // namespace hp
