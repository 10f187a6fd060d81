#include "hangarplan/geometry/grid_world.h"

#include <cmath>
#include <stdexcept>

#include "hangarplan/geometry/errors.h"

namespace hp {

GridWorld::GridWorld(int rows, int cols, double cell_m, std::vector<int> heights_m)
    : rows_(rows), cols_(cols), cell_m_(cell_m), heights_m_(std::move(heights_m)) {
  if (rows <= 0 || cols <= 0 || !(cell_m > 0.0) || !std::isfinite(cell_m))
    throw SettingError(Setting::grid_shape, "GridWorld: rows, cols and cell_m must be positive");
  if (heights_m_.size() != static_cast<std::size_t>(rows) * cols)
    throw SettingError(Setting::grid_shape, "GridWorld: heights_m must hold rows*cols values");
}

CellMask GridWorld::blocked_at(int layer_m) const {
  CellMask mask(rows_, cols_);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c)
      if (height_m({r, c}) >= layer_m) mask.set_blocked({r, c}, true);
  return mask;
}

std::optional<Cell> GridWorld::cell_at(Vec2 p) const {
  if (!bounds().contains(p)) return std::nullopt;
  const int col = std::min(static_cast<int>(std::floor(p.x / cell_m_)), cols_ - 1);
  const int row = std::min(static_cast<int>(std::floor(p.y / cell_m_)), rows_ - 1);
  return Cell{row, col};
}

GridPoint GridWorld::to_grid_units(Vec2 p) const {
  const double scale = static_cast<double>(kGridUnitsPerCell) / cell_m_;
  return {std::llround(p.x * scale), std::llround(p.y * scale)};
}

}  // namespace hp
