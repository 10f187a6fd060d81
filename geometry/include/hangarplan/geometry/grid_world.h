#pragma once
// The paper's layered grid world: rows x cols square cells of side cell_m, each with a building
// height H in {0} ∪ layers. At layer h the blocked cells are B(h) = {cells with H >= h}.

#include <optional>
#include <vector>

#include "hangarplan/geometry/cell_mask.h"
#include "hangarplan/geometry/vec.h"

namespace hp {

class GridWorld {
 public:
  // heights_m is row-major with row 0 (the southmost row, the paper's row 1) first.
  GridWorld(int rows, int cols, double cell_m, std::vector<int> heights_m);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  double cell_m() const { return cell_m_; }
  Rect bounds() const { return {{0.0, 0.0}, {cols_ * cell_m_, rows_ * cell_m_}}; }

  int height_m(Cell c) const { return heights_m_[static_cast<std::size_t>(c.row) * cols_ + c.col]; }
  const std::vector<int>& heights_m() const { return heights_m_; }
  bool in_map(Cell c) const { return c.row >= 0 && c.row < rows_ && c.col >= 0 && c.col < cols_; }

  // B(h): cells whose building is at least layer_m tall.
  CellMask blocked_at(int layer_m) const;
  // Cells that hold any building (H > 0).
  CellMask buildings() const { return blocked_at(1); }

  Vec2 cell_centre(Cell c) const { return {(c.col + 0.5) * cell_m_, (c.row + 0.5) * cell_m_}; }
  // The cell whose closed square holds p (the lower-left one on shared edges), if p is on the map.
  std::optional<Cell> cell_at(Vec2 p) const;
  // p in exact grid units (rounded to 1/2^20 cell).
  GridPoint to_grid_units(Vec2 p) const;

 private:
  int rows_;
  int cols_;
  double cell_m_;
  std::vector<int> heights_m_;
};

}  // namespace hp
