#pragma once
// An independent, deliberately simple implementation of the cell-interior rule for the tests:
// every blocked cell is tested on its own with exact rational clipping (no cell walking). The
// closed-square rule of segment_touches_blocked likewise.

#include "hangarplan/geometry/cell_mask.h"

namespace hp::test {

bool brute_force_crosses(const CellMask& mask, GridPoint a, GridPoint b);
// The closed-square rule (segment_touches_blocked): touching a corner or an edge counts.
bool brute_force_touches(const CellMask& mask, GridPoint a, GridPoint b);

}  // namespace hp::test
