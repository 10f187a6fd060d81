#include "hangarplan/geometry/layer_raster.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

namespace hp {

GridPoint LayerRaster::to_units(Vec2 p) const {
  const double scale = static_cast<double>(kGridUnitsPerCell) / cell_m;
  return {std::llround((p.x - origin.x) * scale), std::llround((p.y - origin.y) * scale)};
}

namespace {

// Grows the occupied cells by a square of grow_cells: a segment outside the grown cells' open
// interiors keeps more than clearance_m from every occupied cell.
LayerRaster grow(LayerRaster& r, int rows, int cols, double clearance_m) {
  r.grow_cells = static_cast<int>(std::floor(clearance_m / r.cell_m)) + 1;
  r.grown = CellMask(rows, cols);
  const int g = r.grow_cells;
  // Separable: rows first, then columns.
  CellMask horizontal(rows, cols);
  for (int row = 0; row < rows; ++row) {
    int last = -1000000;
    for (int col = 0; col < cols + g; ++col) {
      if (col < cols && r.occupied.blocked({row, col})) last = col;
      const int target = col - g;
      if (target >= 0 && col - last <= 2 * g) horizontal.set_blocked({row, target}, true);
    }
  }
  for (int col = 0; col < cols; ++col) {
    int last = -1000000;
    for (int row = 0; row < rows + g; ++row) {
      if (row < rows && horizontal.blocked({row, col})) last = row;
      const int target = row - g;
      if (target >= 0 && row - last <= 2 * g) r.grown.set_blocked({target, col}, true);
    }
  }
  return std::move(r);
}

}  // namespace

LayerRaster rasterize_layer(const octomap::OcTree& tree, Vec3 offset, const Rect& bounds, double cell_m, double z_lo,
                            double z_hi, double clearance_m) {
  LayerRaster r;
  r.origin = bounds.min;
  r.cell_m = cell_m;
  const int cols = std::max(1, static_cast<int>(std::ceil(bounds.width() / cell_m)));
  const int rows = std::max(1, static_cast<int>(std::ceil(bounds.height() / cell_m)));
  r.occupied = CellMask(rows, cols);
  if (tree.getRoot()) {
    // The query box, clamped to the octree's key range (OctoMap's box iterator misbehaves on a box
    // that reaches outside it; its metric bounds would cost a walk over all leaves).
    const double limit = tree.getResolution() * ((1 << (tree.getTreeDepth() - 1)) - 1);
    const double tx0 = -limit, ty0 = -limit, tz0 = -limit, tx1 = limit, ty1 = limit, tz1 = limit;
    const octomap::point3d lo(static_cast<float>(std::max(bounds.min.x - offset.x, tx0)), static_cast<float>(std::max(bounds.min.y - offset.y, ty0)),
                              static_cast<float>(std::max(z_lo - offset.z, tz0)));
    const octomap::point3d hi(static_cast<float>(std::min(bounds.max.x - offset.x, tx1)), static_cast<float>(std::min(bounds.max.y - offset.y, ty1)),
                              static_cast<float>(std::min(z_hi - offset.z, tz1)));
    if (lo.x() > hi.x() || lo.y() > hi.y() || lo.z() > hi.z()) return grow(r, rows, cols, clearance_m);
    for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
      if (!tree.isNodeOccupied(*it)) continue;
      const double h = 0.5 * it.getSize();
      const double cz = it.getZ() + offset.z;
      if (cz + h < z_lo || cz - h > z_hi) continue;
      const double x0 = it.getX() + offset.x - h, x1 = it.getX() + offset.x + h;
      const double y0 = it.getY() + offset.y - h, y1 = it.getY() + offset.y + h;
      // Every raster cell that the leaf's footprint overlaps (closed: touching counts).
      const int c0 = std::max(0, static_cast<int>(std::floor((x0 - r.origin.x) / cell_m)) - (std::fmod(x0 - r.origin.x, cell_m) == 0.0));
      const int c1 = std::min(cols - 1, static_cast<int>(std::floor((x1 - r.origin.x) / cell_m)));
      const int r0 = std::max(0, static_cast<int>(std::floor((y0 - r.origin.y) / cell_m)) - (std::fmod(y0 - r.origin.y, cell_m) == 0.0));
      const int r1 = std::min(rows - 1, static_cast<int>(std::floor((y1 - r.origin.y) / cell_m)));
      for (int row = r0; row <= r1; ++row)
        for (int col = c0; col <= c1; ++col) r.occupied.set_blocked({row, col}, true);
    }
  }
  return grow(r, rows, cols, clearance_m);
}

}  // namespace hp
