#pragma once
// LayerSpace over the paper's grid at one layer: the lattice is the cell corners, a segment is free
// iff it does not cross the open interior of a cell with H >= layer (exact, see cell_mask.h).

#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/planning/layer_space.h"

namespace hp {

class GridLayerSpace final : public LayerSpace {
 public:
  GridLayerSpace(const GridWorld& world, int layer_m);

  double altitude_m() const override { return layer_m_; }
  Rect bounds() const override { return world_.bounds(); }
  const Lattice& lattice() const override { return lattice_; }
  bool segment_free(Vec2 a, Vec2 b) const override;
  // Blocked cells among the cells whose centres lie in r (the paper's inclusive cell count).
  double blocked_ratio(const Rect& r) const override;
  bool lattice_cell_blocked(LatticeIndex cell) const override {
    return cell.i >= 0 && cell.j >= 0 && cell.i < blocked_.cols() && cell.j < blocked_.rows() &&
           blocked_.blocked({cell.j, cell.i});
  }

  const CellMask& blocked() const { return blocked_; }

 private:
  const GridWorld& world_;
  int layer_m_;
  CellMask blocked_;
  Lattice lattice_;
};

}  // namespace hp
