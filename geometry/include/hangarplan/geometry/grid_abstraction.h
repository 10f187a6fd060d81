#pragma once
// The paper's grid abstraction of a real city: per square cell, the tallest geometry in it (measured
// above the ground under it; what stands less than building_min_m above the ground is the ground)
// rounded up to the next layer (the top layer if taller than all), as the paper models buildings;
// and, per layer, which cells hold geometry within the drone's clearance of the height that layer is
// flown at there, to tell how far the abstraction agrees with the city. Cells where hangars stand are cleared, as the paper's
// hangars stand on building-free cells.

#include <functional>
#include <map>
#include <vector>

#include "hangarplan/geometry/cell_mask.h"
#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/geometry/vec.h"

namespace hp {

class SceneTiles;

struct GridAbstraction {
  Vec2 origin;  // planning frame of the grid's south-west corner
  GridWorld world;
  int cleared = 0;                      // hangar cells forced free
  std::map<int, CellMask> geometry_at;  // per layer: cells holding geometry within the clearance of it
};

struct GridAbstractionConfig {
  Rect area;                    // the planning frame's rectangle to cover (from its south-west corner)
  double cell_m = 20.0;
  std::vector<int> layers_m;    // ascending
  double clearance_m = 0.0;     // the drone's radius + safety margin
  std::vector<Vec2> hangars_xy; // cells holding one of these are cleared
  // The ground's height under a point, and the height layer h is flown at over it (planning frame);
  // none: z = 0 and z = h.
  std::function<double(Vec2)> ground_m;
  std::function<double(int, Vec2)> layer_height_m;
  double building_min_m = 2.0;
};

// From the octree leaves of every tile.
GridAbstraction rasterize_to_grid(const SceneTiles& tiles, const GridAbstractionConfig& config);

}  // namespace hp
