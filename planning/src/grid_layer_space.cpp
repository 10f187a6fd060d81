#include "hangarplan/planning/grid_layer_space.h"

#include <cmath>

namespace hp {

GridLayerSpace::GridLayerSpace(const GridWorld& world, int layer_m)
    : world_(world),
      layer_m_(layer_m),
      blocked_(world.blocked_at(layer_m)),
      lattice_{{0.0, 0.0}, world.cell_m(), world.cols(), world.rows()} {}

bool GridLayerSpace::segment_free(Vec2 a, Vec2 b) const {
  return !segment_crosses_blocked(blocked_, world_.to_grid_units(a), world_.to_grid_units(b));
}

double GridLayerSpace::blocked_ratio(const Rect& r) const {
  const double d = world_.cell_m();
  // Cells with centre (c + 0.5) d in [min, max].
  const int col_lo = static_cast<int>(std::ceil(r.min.x / d - 0.5));
  const int col_hi = static_cast<int>(std::floor(r.max.x / d - 0.5));
  const int row_lo = static_cast<int>(std::ceil(r.min.y / d - 0.5));
  const int row_hi = static_cast<int>(std::floor(r.max.y / d - 0.5));
  const int cols = std::min(col_hi, world_.cols() - 1) - std::max(col_lo, 0) + 1;
  const int rows = std::min(row_hi, world_.rows() - 1) - std::max(row_lo, 0) + 1;
  if (cols <= 0 || rows <= 0) return 0.0;
  return static_cast<double>(blocked_.count_blocked(row_lo, row_hi, col_lo, col_hi)) / (cols * rows);
}

}  // namespace hp
