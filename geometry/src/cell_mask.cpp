#include "hangarplan/geometry/cell_mask.h"

#include <algorithm>
#include <utility>

namespace hp {
namespace {

__extension__ typedef __int128 Wide;  // exact products of 64-bit coordinates

Wide floor_div(Wide a, Wide b) {  // b > 0
  Wide q = a / b;
  if (a % b != 0 && a < 0) --q;
  return q;
}

Wide ceil_div(Wide a, Wide b) { return -floor_div(-a, b); }

// Any blocked cell in column col, rows [row_lo, row_hi] (unclamped)?
bool column_blocked(const CellMask& mask, Wide col, Wide row_lo, Wide row_hi) {
  if (col < 0 || col >= mask.cols()) return false;
  const int lo = static_cast<int>(std::max<Wide>(row_lo, 0));
  const int hi = static_cast<int>(std::min<Wide>(row_hi, mask.rows() - 1));
  for (int r = lo; r <= hi; ++r)
    if (mask.blocked({r, static_cast<int>(col)})) return true;
  return false;
}

}  // namespace

int CellMask::count_blocked(int row_lo, int row_hi, int col_lo, int col_hi) const {
  row_lo = std::max(row_lo, 0);
  col_lo = std::max(col_lo, 0);
  row_hi = std::min(row_hi, rows_ - 1);
  col_hi = std::min(col_hi, cols_ - 1);
  int n = 0;
  for (int r = row_lo; r <= row_hi; ++r)
    for (int c = col_lo; c <= col_hi; ++c) n += bits_[index({r, c})];
  return n;
}

bool segment_crosses_blocked(const CellMask& mask, GridPoint a, GridPoint b) {
  constexpr Wide S = kGridUnitsPerCell;
  if (a.x > b.x) std::swap(a, b);
  const Wide dx = Wide{b.x} - a.x;
  const Wide dy = Wide{b.y} - a.y;

  if (dx == 0 && dy == 0) {
    if (a.x % S == 0 || a.y % S == 0) return false;  // on a grid line
    return column_blocked(mask, floor_div(a.x, S), floor_div(a.y, S), floor_div(a.y, S));
  }
  if (dx == 0) {
    if (a.x % S == 0) return false;  // runs along a vertical grid line
    const Wide y_lo = std::min(a.y, b.y);
    const Wide y_hi = std::max(a.y, b.y);
    return column_blocked(mask, floor_div(a.x, S), floor_div(y_lo, S), ceil_div(y_hi, S) - 1);
  }

  // Walk the columns the segment spans. Within one column's open x-range the segment's y values form
  // an open interval (or one value if horizontal); the rows whose open y-range meets it are blocked
  // candidates. All y values are kept multiplied by dx so that they stay integers.
  const Wide col_first = std::max<Wide>(floor_div(a.x, S), 0);
  const Wide col_last = std::min<Wide>(ceil_div(b.x, S) - 1, mask.cols() - 1);
  for (Wide col = col_first; col <= col_last; ++col) {
    if (dy == 0) {
      if (a.y % S == 0) return false;  // runs along a horizontal grid line
      const Wide row = floor_div(a.y, S);
      if (column_blocked(mask, col, row, row)) return true;
      continue;
    }
    const Wide lo = std::max<Wide>(a.x, col * S);
    const Wide hi = std::min<Wide>(b.x, (col + 1) * S);
    const Wide y_at_lo = Wide{a.y} * dx + (lo - a.x) * dy;
    const Wide y_at_hi = Wide{a.y} * dx + (hi - a.x) * dy;
    const Wide ya = std::min(y_at_lo, y_at_hi);
    const Wide yb = std::max(y_at_lo, y_at_hi);
    if (column_blocked(mask, col, floor_div(ya, S * dx), ceil_div(yb, S * dx) - 1)) return true;
  }
  return false;
}

}  // namespace hp
