#pragma once
// Shortcutting, an extra step after a sampling planner (not part of the paper's IRRT): from each
// waypoint, jump to the farthest later waypoint that it sees directly. The result is never longer
// (triangle inequality) and every new segment is checked with the space's own test.

#include <vector>

#include "hangarplan/planning/layer_space.h"

namespace hp {

std::vector<Vec2> shortcut_path(const LayerSpace& space, const std::vector<Vec2>& path);

// The shortcut path pulled tight: round after round each corner is cut by the longest chord (equal
// lengths back along both its segments, at most half of each) that the space's own test finds
// free, then shortcut again, until a round gains less than tolerance_m. Shortcutting alone keeps the
// planner's lattice vertices, and a path round a building's corner between them stays a few
// per cent long; cut corners converge to the taut path in the path's own way round the obstacles.
// Never longer than the path it is given, every segment checked.
std::vector<Vec2> tighten_path(const LayerSpace& space, const std::vector<Vec2>& path, double tolerance_m = 0.01);

}  // namespace hp
