#include "hangarplan/geometry/grid_route_check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace hp {

GridRouteCheck::GridRouteCheck(const GridWorld& world) : world_(world) {
  for (int r = 0; r < world.rows(); ++r)
    for (int c = 0; c < world.cols(); ++c)
      if (const int h = world.height_m({r, c}); h > 0 && !masks_.count(h)) masks_.emplace(h, world.blocked_at(h));
}

std::optional<GridCollision> find_grid_collision(const GridWorld& world, const std::vector<Vec3>& waypoints) {
  return GridRouteCheck(world)(waypoints);
}

std::optional<GridCollision> GridRouteCheck::operator()(const std::vector<Vec3>& waypoints) const {
  for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
    const Vec3 a = waypoints[k];
    const Vec3 b = waypoints[k + 1];
    const double z = std::min(a.z, b.z);
    // Buildings have integer heights: H >= z  <=>  H >= ceil(z); at z <= 0 every building counts.
    const int lowest = std::max(1, static_cast<int>(std::ceil(z)));
    const auto it = masks_.lower_bound(lowest);
    if (it == masks_.end()) continue;  // no building that high
    if (segment_crosses_blocked(it->second, world_.to_grid_units({a.x, a.y}), world_.to_grid_units({b.x, b.y}))) {
      std::ostringstream out;
      out << "segment " << k << " from (" << a.x << ", " << a.y << ", " << a.z << ") to (" << b.x << ", " << b.y
          << ", " << b.z << ") crosses a building of height >= " << lowest << " m";
      return GridCollision{k, out.str()};
    }
  }
  return std::nullopt;
}

}  // namespace hp
