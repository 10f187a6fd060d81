#pragma once
// A leg as flown: take off vertically from the start hangar to the layer, follow the horizontal path,
// descend vertically onto the goal hangar. Its 3-D length is what the energy model charges for.

#include <vector>

#include "hangarplan/geometry/vec.h"

namespace hp {

// Removes interior points that lie exactly on the segment between their neighbours.
std::vector<Vec2> drop_collinear_points(const std::vector<Vec2>& path);

// start_z_m / goal_z_m: the hangars' pad heights; the horizontal part flies at altitude_m.
std::vector<Vec3> leg_waypoints(const std::vector<Vec2>& horizontal, double start_z_m, double goal_z_m,
                                double altitude_m);

double polyline_length(const std::vector<Vec3>& path);

}  // namespace hp
