#pragma once
// A city of any size from a few real blocks: copies of the blocks laid on a square street grid, one
// per cell, each turned by a multiple of 90 degrees and mirrored or not (seeded), so that the city
// is real geometry in every cell without being one block repeated the same way. `hangarplan mosaic`
// makes the city-scale scenario from the NYC tiles in ../shared/data/cities with it.

#include <cstdint>
#include <vector>

#include "hangarplan/geometry/triangle_mesh.h"

namespace hp {

struct MosaicConfig {
  double size_m = 10000.0;  // the city's side, rounded to whole cells
  double cell_m = 1000.0;   // a block and its streets; the streets run along the cell borders
  std::uint64_t seed = 7;
};

// Throws SettingError (mosaic_blocks) if a block (its footprint, turned) does not fit in a cell with 10 m
// of street on every side. The mosaic covers [0, n cell_m] on both axes, z as the blocks have it.
TriangleMesh make_mosaic(const std::vector<TriangleMesh>& blocks, const MosaicConfig& config);

// Cells per side for a size.
int mosaic_cells(const MosaicConfig& config);

}  // namespace hp
