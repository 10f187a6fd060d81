#pragma once
// The independent re-check of a flown route against the grid world: buildings are the prisms
// (open cell interior) x [0, H]. A horizontal segment at altitude z collides with every building of
// H >= z (the paper's rule: a 30 m building blocks the 30 m layer); a vertical segment collides where
// it stands strictly inside a building's cell below its top; a sloped segment is judged by its
// lowest point (conservative).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hangarplan/geometry/grid_world.h"

namespace hp {

struct GridCollision {
  std::size_t segment = 0;  // index of the first colliding segment (waypoint k to k + 1)
  std::string description;
};

// The check over one world, its obstacle masks made once (one per distinct building height: the
// cells of H >= z are those of the lowest height >= z). Safe to call from several threads at once.
class GridRouteCheck {
 public:
  explicit GridRouteCheck(const GridWorld& world);
  std::optional<GridCollision> operator()(const std::vector<Vec3>& waypoints) const;

 private:
  const GridWorld& world_;
  std::map<int, CellMask> masks_;  // by building height: the cells at least that high
};

std::optional<GridCollision> find_grid_collision(const GridWorld& world, const std::vector<Vec3>& waypoints);

}  // namespace hp
