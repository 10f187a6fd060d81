#include "hangarplan/geometry/layer_raster.h"

#include <algorithm>
#include <cmath>

namespace hp {

GridPoint LayerRaster::to_units(Vec2 p) const {
  const double scale = static_cast<double>(kGridUnitsPerCell) / cell_m;
  return {std::llround((p.x - origin.x) * scale), std::llround((p.y - origin.y) * scale)};
}

namespace {

std::pair<int, int> raster_shape(const Rect& bounds, double cell_m) {
  return {std::max(1, static_cast<int>(std::ceil(bounds.height() / cell_m))), std::max(1, static_cast<int>(std::ceil(bounds.width() / cell_m)))};
}

}  // namespace

LayerRaster empty_layer_raster(const Rect& bounds, double cell_m) {
  LayerRaster r;
  r.origin = bounds.min;
  r.cell_m = cell_m;
  const auto [rows, cols] = raster_shape(bounds, cell_m);
  r.occupied = CellMask(rows, cols);
  return r;
}

std::uint64_t layer_raster_bytes(const Rect& bounds, double cell_m) { return 2 * layer_raster_grow_bytes(bounds, cell_m); }

std::uint64_t layer_raster_grow_bytes(const Rect& bounds, double cell_m) {
  const auto [rows, cols] = raster_shape(bounds, cell_m);
  return CellMask::bytes(rows, cols);
}

// Grows the occupied cells by a square of grow_cells: a segment outside the grown cells' open
// interiors keeps more than clearance_m from every occupied cell.
void grow_layer_raster(LayerRaster& r, double clearance_m) {
  const int rows = r.occupied.rows(), cols = r.occupied.cols();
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
}

std::vector<CellBlock> layer_raster_marks(const LayerRaster& r, const VoxelColumns& voxels, Vec3 offset, const ColumnBand& band, double clearance_m) {
  const int rows = r.occupied.rows(), cols = r.occupied.cols();
  const double cell_m = r.cell_m;
  auto tree_band = [&](Vec2 lo, Vec2 hi) {
    const Rect grown{{lo.x + offset.x - clearance_m, lo.y + offset.y - clearance_m}, {hi.x + offset.x + clearance_m, hi.y + offset.y + clearance_m}};
    const auto [z_lo, z_hi] = band(grown);
    return std::pair<double, double>{z_lo - offset.z, z_hi - offset.z};
  };
  std::vector<CellBlock> out;
  voxels.for_each_column_meeting_band(tree_band, [&](Vec2 lo, Vec2 hi) {
    const double x0 = lo.x + offset.x - r.origin.x, x1 = hi.x + offset.x - r.origin.x;
    const double y0 = lo.y + offset.y - r.origin.y, y1 = hi.y + offset.y - r.origin.y;
    // Every raster cell that the column's footprint meets (closed: touching counts).
    const int c0 = std::max(0, static_cast<int>(std::ceil(x0 / cell_m)) - 1), c1 = std::min(cols - 1, static_cast<int>(std::floor(x1 / cell_m)));
    const int r0 = std::max(0, static_cast<int>(std::ceil(y0 / cell_m)) - 1), r1 = std::min(rows - 1, static_cast<int>(std::floor(y1 / cell_m)));
    if (r0 <= r1 && c0 <= c1) out.push_back({r0, r1, c0, c1});
  });
  return out;
}

void apply_layer_marks(LayerRaster& r, const std::vector<CellBlock>& marks) {
  for (const CellBlock& b : marks)
    for (int row = b.row0; row <= b.row1; ++row)
      for (int col = b.col0; col <= b.col1; ++col) r.occupied.set_blocked({row, col}, true);
}

void mark_layer_raster(LayerRaster& r, const VoxelColumns& voxels, Vec3 offset, const ColumnBand& band, double clearance_m) {
  apply_layer_marks(r, layer_raster_marks(r, voxels, offset, band, clearance_m));
}

LayerRaster rasterize_layer(const VoxelColumns& voxels, Vec3 offset, const Rect& bounds, double cell_m, double z_lo, double z_hi,
                            double clearance_m) {
  LayerRaster r = empty_layer_raster(bounds, cell_m);
  mark_layer_raster(r, voxels, offset, [&](const Rect&) { return std::pair<double, double>{z_lo, z_hi}; }, clearance_m);
  grow_layer_raster(r, clearance_m);
  return r;
}

}  // namespace hp
