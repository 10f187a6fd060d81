#pragma once
// The seeded building generator for the paper's grid (DESIGN.md item 4): exactly the requested number
// of buildings per height, on uniformly random cells that are not reserved (cells holding hangars).

#include <map>
#include <vector>

#include "hangarplan/geometry/cell_mask.h"
#include "hangarplan/geometry/rng.h"

namespace hp {

// counts maps building height (m) to the number of cells of that height. Returns row-major heights.
// Throws SettingError (building_counts) if the counts need more cells than are free.
std::vector<int> generate_building_heights(int rows, int cols, const std::map<int, int>& counts,
                                           const std::vector<Cell>& reserved, Rng& rng);

}  // namespace hp
