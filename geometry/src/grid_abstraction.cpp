#include "hangarplan/geometry/grid_abstraction.h"

#include <algorithm>
#include <cmath>

#include <octomap/OcTree.h>

#include "hangarplan/geometry/scene_tiles.h"

namespace hp {

GridAbstraction rasterize_to_grid(const SceneTiles& tiles, const GridAbstractionConfig& config) {
  const Rect& area = config.area;
  const double cell_m = config.cell_m;
  const std::vector<int>& layers = config.layers_m;
  const int cols = std::max(1, static_cast<int>(std::ceil(area.width() / cell_m)));
  const int rows = std::max(1, static_cast<int>(std::ceil(area.height() / cell_m)));
  std::vector<double> top(static_cast<std::size_t>(rows) * cols, 0.0);
  std::map<int, CellMask> present;
  for (int h : layers) present.emplace(h, CellMask(rows, cols));
  tiles.for_each_octree([&](const octomap::OcTree& tree, Vec3 offset) {
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      if (!tree.isNodeOccupied(*it)) continue;
      const double h = 0.5 * it.getSize();
      const double x0 = it.getX() + offset.x - h - area.min.x, x1 = x0 + 2 * h;
      const double y0 = it.getY() + offset.y - h - area.min.y, y1 = y0 + 2 * h;
      const double z0 = it.getZ() + offset.z - h, z1 = it.getZ() + offset.z + h;
      const Vec2 centre{it.getX() + offset.x, it.getY() + offset.y};
      const double ground = config.ground_m ? config.ground_m(centre) : 0.0;
      if (z1 - ground <= config.building_min_m) continue;  // the ground, or what lies on it
      // Cells whose open square the leaf's footprint overlaps.
      for (int r = std::max(0, static_cast<int>(std::floor(y0 / cell_m))); r < rows && r * cell_m < y1; ++r)
        for (int c = std::max(0, static_cast<int>(std::floor(x0 / cell_m))); c < cols && c * cell_m < x1; ++c) {
          if ((r + 1) * cell_m <= y0 || (c + 1) * cell_m <= x0) continue;
          top[static_cast<std::size_t>(r) * cols + c] = std::max(top[static_cast<std::size_t>(r) * cols + c], z1 - ground);
          for (int layer : layers) {
            const double flown = config.layer_height_m ? config.layer_height_m(layer, centre) : layer;
            if (z1 > flown - config.clearance_m && z0 < flown + config.clearance_m) present.at(layer).set_blocked({r, c}, true);
          }
        }
    }
  });
  std::vector<int> heights(top.size(), 0);
  for (std::size_t k = 0; k < top.size(); ++k) {
    if (top[k] <= 0.0) continue;
    heights[k] = layers.back();
    for (int h : layers)
      if (top[k] <= h) {
        heights[k] = h;
        break;
      }
  }
  GridAbstraction g{area.min, GridWorld(rows, cols, cell_m, heights), 0, std::move(present)};
  for (Vec2 xy : config.hangars_xy) {
    const auto cell = g.world.cell_at(xy - g.origin);
    if (!cell || heights[static_cast<std::size_t>(cell->row) * cols + cell->col] == 0) continue;
    heights[static_cast<std::size_t>(cell->row) * cols + cell->col] = 0;
    ++g.cleared;
  }
  g.world = GridWorld(rows, cols, cell_m, heights);
  return g;
}

}  // namespace hp
