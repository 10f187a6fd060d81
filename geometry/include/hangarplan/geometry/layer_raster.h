#pragma once
// A layer's obstacles as a 2-D raster: the xy cells whose column holds an occupied voxel within the
// layer's height band (altitude +- the drone's clearance). The planners test segments against it with
// the exact cell rule of cell_mask.h after growing it by more than the clearance, so the raster is
// conservative; FCL stays the authority on every output leg.

#include <functional>
#include <utility>
#include <vector>

#include "hangarplan/geometry/cell_mask.h"
#include "hangarplan/geometry/vec.h"
#include "hangarplan/geometry/voxel_columns.h"

namespace hp {

struct LayerRaster {
  Vec2 origin;            // planning frame: south-west corner of cell (0, 0)
  double cell_m = 1.0;
  CellMask occupied{1, 1};  // occupied within the band
  CellMask grown{1, 1};     // occupied grown by grow_cells (a square), what the planners see
  int grow_cells = 0;

  GridPoint to_units(Vec2 p) const;
};

// A raster is built in three steps, so that the voxels can come tile by tile: an empty raster over
// bounds (the planning-frame rectangle to cover), the occupied cells marked from each set of voxels
// (whose frame, the octree's, is the planning frame minus tree_offset_m), then grown by
// grow_cells = floor(clearance_m / cell) + 1. rasterize_layer does all three for one set of voxels
// and one band (z_lo to z_hi) everywhere.
using ColumnBand = std::function<std::pair<double, double>(const Rect&)>;
LayerRaster empty_layer_raster(const Rect& bounds, double cell_m);
// What a raster over bounds takes once grown (both masks), and one more mask while it grows.
std::uint64_t layer_raster_bytes(const Rect& bounds, double cell_m);
std::uint64_t layer_raster_grow_bytes(const Rect& bounds, double cell_m);
// Marks the cells that a column holding an occupied voxel within its band meets; band(r) gives z_lo,
// z_hi (planning frame) for a column whose footprint, grown by the clearance, is r.
void mark_layer_raster(LayerRaster& raster, const VoxelColumns& voxels, Vec3 tree_offset_m, const ColumnBand& band, double clearance_m);
// The same in two halves, so that tiles can be read at once and marked one at a time: the cells to
// mark (the raster only read; band must allow calls from several threads), then marked. Marks
// only add, so the order the tiles come in does not matter.
struct CellBlock {
  int row0, row1, col0, col1;  // both ends included
};
std::vector<CellBlock> layer_raster_marks(const LayerRaster& raster, const VoxelColumns& voxels, Vec3 tree_offset_m, const ColumnBand& band,
                                          double clearance_m);
void apply_layer_marks(LayerRaster& raster, const std::vector<CellBlock>& marks);
void grow_layer_raster(LayerRaster& raster, double clearance_m);

LayerRaster rasterize_layer(const VoxelColumns& voxels, Vec3 tree_offset_m, const Rect& bounds, double cell_m, double z_lo,
                            double z_hi, double clearance_m);

}  // namespace hp
