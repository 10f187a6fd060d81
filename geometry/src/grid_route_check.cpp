#include "hangarplan/geometry/grid_route_check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace hp {

std::optional<GridCollision> find_grid_collision(const GridWorld& world, const std::vector<Vec3>& waypoints) {
  std::map<int, CellMask> masks;  // by the lowest building height that collides
  for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
    const Vec3 a = waypoints[k];
    const Vec3 b = waypoints[k + 1];
    const double z = std::min(a.z, b.z);
    // Buildings have integer heights: H >= z  <=>  H >= ceil(z); at z <= 0 every building counts.
    const int lowest = std::max(1, static_cast<int>(std::ceil(z)));
    auto it = masks.find(lowest);
    if (it == masks.end()) it = masks.emplace(lowest, world.blocked_at(lowest)).first;
    if (segment_crosses_blocked(it->second, world.to_grid_units({a.x, a.y}), world.to_grid_units({b.x, b.y}))) {
      std::ostringstream out;
      out << "segment " << k << " from (" << a.x << ", " << a.y << ", " << a.z << ") to (" << b.x << ", " << b.y
          << ", " << b.z << ") crosses a building of height >= " << lowest << " m";
      return GridCollision{k, out.str()};
    }
  }
  return std::nullopt;
}

}  // namespace hp
