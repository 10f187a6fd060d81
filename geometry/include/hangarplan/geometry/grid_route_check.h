#pragma once
// The independent re-check of a flown route against the grid world: buildings are the prisms
// (open cell interior) x [0, H]. A horizontal segment at altitude z collides with every building of
// H >= z (the paper's rule: a 30 m building blocks the 30 m layer); a vertical segment collides where
// it stands strictly inside a building's cell below its top; a sloped segment is judged by its
// lowest point (conservative).

#include <optional>
#include <string>
#include <vector>

#include "hangarplan/geometry/grid_world.h"

namespace hp {

struct GridCollision {
  std::size_t segment = 0;  // index of the first colliding segment (waypoint k to k + 1)
  std::string description;
};

std::optional<GridCollision> find_grid_collision(const GridWorld& world, const std::vector<Vec3>& waypoints);

}  // namespace hp
