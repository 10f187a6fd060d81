#include "hangarplan/geometry/mosaic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/rng.h"

namespace hp {

int mosaic_cells(const MosaicConfig& c) { return std::max(1, static_cast<int>(std::lround(c.size_m / c.cell_m))); }

TriangleMesh make_mosaic(const std::vector<TriangleMesh>& blocks, const MosaicConfig& config) {
  if (blocks.empty()) throw SettingError(Setting::mosaic_blocks, "a mosaic needs at least one block");
  for (const TriangleMesh& b : blocks) {
    const Box3 box = b.bounds();
    if (std::max(box.max.x - box.min.x, box.max.y - box.min.y) > config.cell_m - 20.0)
      throw SettingError(Setting::mosaic_blocks, "a block is wider than a mosaic cell less its streets");
  }
  const int n = mosaic_cells(config);
  Rng rng(config.seed);
  TriangleMesh out;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const TriangleMesh& block = blocks[rng.below(blocks.size())];
      const int turns = static_cast<int>(rng.below(4));
      const bool mirrored = rng.below(2) == 1;
      const Box3 box = block.bounds();
      const Vec2 centre{0.5 * (box.min.x + box.max.x), 0.5 * (box.min.y + box.max.y)};
      const Vec2 target{(i + 0.5) * config.cell_m, (j + 0.5) * config.cell_m};
      TriangleMesh placed = block;
      for (Vec3& v : placed.vertices) {
        double x = v.x - centre.x, y = v.y - centre.y;
        if (mirrored) x = -x;
        for (int t = 0; t < turns; ++t) {  // a quarter turn is exact in floating point
          const double x0 = x;
          x = -y;
          y = x0;
        }
        v = {target.x + x, target.y + y, v.z};
      }
      if (mirrored)  // a mirror turns the triangles inside out: swap two corners to keep them outward
        for (auto& t : placed.triangles) std::swap(t[1], t[2]);
      out.append(placed);
    }
  return out;
}

}  // namespace hp
