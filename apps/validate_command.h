#pragma once
// hangarplan validate: how far the paper's grid abstraction can be trusted over a real city. The mesh
// is rasterized to the paper's grid (H = the tallest geometry in a cell, rounded up to the next layer;
// above the top layer it blocks every layer), the scenario is planned in grid mode, and every grid
// route is checked against the real geometry (FCL against the octree and CGAL against the triangles).
// Also the per-layer agreement of the cells with the geometry at that layer's altitude.

#include <optional>
#include <ostream>
#include <string>

#include "hangarplan/geometry/diagnostics.h"

namespace hp {

struct ValidateOptions {
  std::string scenario;
  double cell_m = 20.0;
  std::string json;  // report file; empty: print only
  std::optional<std::string> cache_dir;
};

// 0: validated (whether or not routes collide: that is the finding), 1: no grid route could be
// planned; errors by exception.
int run_validate_command(const ValidateOptions& options, Diagnostics& diagnostics, std::ostream& out, std::ostream& err);

}  // namespace hp
