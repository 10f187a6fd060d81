#pragma once
// An independent, deliberately simple implementation of the cell-interior rule for the tests:
// every blocked cell is tested on its own with exact rational clipping (no cell walking).

#include "hangarplan/geometry/cell_mask.h"

namespace hp::test {

bool brute_force_crosses(const CellMask& mask, GridPoint a, GridPoint b);

}  // namespace hp::test
