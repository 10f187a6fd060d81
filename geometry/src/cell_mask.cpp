#include "hangarplan/geometry/cell_mask.h"

#include <algorithm>
#include <cstdlib>
#include <utility>

namespace hp {
namespace {

__extension__ typedef __int128 Wide;  // exact products of any 64-bit coordinates

template <class Int>
Int floor_div(Int a, Int b) {  // b > 0
  Int q = a / b;
  if (a % b != 0 && a < 0) --q;
  return q;
}

template <class Int>
Int ceil_div(Int a, Int b) {
  return -floor_div<Int>(-a, b);
}

// Any blocked cell in column col, rows [row_lo, row_hi] (unclamped)?
template <class Int>
bool column_blocked(const CellMask& mask, Int col, Int row_lo, Int row_hi) {
  if (col < 0 || col >= mask.cols()) return false;
  const int lo = static_cast<int>(std::max<Int>(row_lo, 0));
  const int hi = static_cast<int>(std::min<Int>(row_hi, mask.rows() - 1));
  for (int r = lo; r <= hi; ++r)
    if (mask.blocked({r, static_cast<int>(col)})) return true;
  return false;
}

// Both walks go west to east: swaps the ends so that a.x <= b.x and returns (dx >= 0, dy).
template <class Int>
std::pair<Int, Int> order_west_to_east(GridPoint& a, GridPoint& b) {
  if (a.x > b.x) std::swap(a, b);
  return {Int{b.x} - a.x, Int{b.y} - a.y};
}

// The segment's y values over column col's x-range [col S, (col + 1) S] (clipped to the segment),
// multiplied by dx (> 0) so that they stay integers: (lowest, highest).
template <class Int>
std::pair<Int, Int> column_y_span(GridPoint a, GridPoint b, Int dx, Int dy, Int col) {
  const Int S = kGridUnitsPerCell;
  const Int lo = std::max<Int>(a.x, col * S);
  const Int hi = std::min<Int>(b.x, (col + 1) * S);
  const Int y_at_lo = Int{a.y} * dx + (lo - a.x) * dy;
  const Int y_at_hi = Int{a.y} * dx + (hi - a.x) * dy;
  return {std::min(y_at_lo, y_at_hi), std::max(y_at_lo, y_at_hi)};
}

// The test in integer type Int, which must hold the products of two coordinate differences.
template <class Int>
bool crosses(const CellMask& mask, GridPoint a, GridPoint b) {
  const Int S = kGridUnitsPerCell;
  const auto [dx, dy] = order_west_to_east<Int>(a, b);

  if (dx == 0 && dy == 0) {
    if (a.x % S == 0 || a.y % S == 0) return false;  // on a grid line
    return column_blocked<Int>(mask, floor_div<Int>(a.x, S), floor_div<Int>(a.y, S), floor_div<Int>(a.y, S));
  }
  if (dx == 0) {
    if (a.x % S == 0) return false;  // runs along a vertical grid line
    const Int y_lo = std::min(a.y, b.y);
    const Int y_hi = std::max(a.y, b.y);
    return column_blocked<Int>(mask, floor_div<Int>(a.x, S), floor_div<Int>(y_lo, S), ceil_div<Int>(y_hi, S) - 1);
  }

  // Walk the columns the segment spans. Within one column's open x-range the segment's y values form
  // an open interval (or one value if horizontal); the rows whose open y-range meets it are blocked
  // candidates. All y values are kept multiplied by dx so that they stay integers.
  const Int col_first = std::max<Int>(floor_div<Int>(a.x, S), 0);
  const Int col_last = std::min<Int>(ceil_div<Int>(b.x, S) - 1, mask.cols() - 1);
  if (dy == 0) {
    if (a.y % S == 0) return false;  // runs along a horizontal grid line
    const Int row = floor_div<Int>(a.y, S);
    for (Int col = col_first; col <= col_last; ++col)
      if (column_blocked<Int>(mask, col, row, row)) return true;
    return false;
  }
  const Int scale = S * dx;
  for (Int col = col_first; col <= col_last; ++col) {
    const auto [ya, yb] = column_y_span<Int>(a, b, dx, dy, col);
    if (column_blocked<Int>(mask, col, floor_div<Int>(ya, scale), ceil_div<Int>(yb, scale) - 1)) return true;
  }
  return false;
}

// The closed-cell walk: every cell whose closed square the segment meets.
template <class Int>
bool touches(const CellMask& mask, GridPoint a, GridPoint b) {
  const Int S = kGridUnitsPerCell;
  const auto [dx, dy] = order_west_to_east<Int>(a, b);
  // Cells [lo, hi] touched by the closed interval [v0, v1] (scaled by `scale`): a value on a line
  // between two cells touches both.
  auto range = [](Int v0, Int v1, Int scale) {
    const Int lo = floor_div<Int>(v0, scale) - (v0 % scale == 0 ? 1 : 0);
    return std::make_pair(lo, floor_div<Int>(v1, scale));
  };
  const auto [col_lo, col_hi] = range(a.x, b.x, S);
  for (Int col = std::max<Int>(col_lo, 0); col <= std::min<Int>(col_hi, mask.cols() - 1); ++col) {
    const auto [ya, yb] = dx == 0 ? std::pair<Int, Int>{std::min(a.y, b.y), std::max(a.y, b.y)} : column_y_span<Int>(a, b, dx, dy, col);
    const Int scale = dx == 0 ? S : S * dx;
    const auto [row_lo, row_hi] = range(ya, yb, scale);
    if (column_blocked<Int>(mask, col, row_lo, row_hi)) return true;
  }
  return false;
}

constexpr std::int64_t kSmall = std::int64_t{1} << 30;
bool small(GridPoint a, GridPoint b) {
  return std::abs(a.x) < kSmall && std::abs(a.y) < kSmall && std::abs(b.x) < kSmall && std::abs(b.y) < kSmall;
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
  // 64-bit arithmetic suffices when every coordinate is below 2^30 in magnitude (products of two
  // differences stay below 2^62, and S * dx too); it is several times faster than 128-bit division.
  return small(a, b) ? crosses<std::int64_t>(mask, a, b) : crosses<Wide>(mask, a, b);
}

bool segment_touches_blocked(const CellMask& mask, GridPoint a, GridPoint b) {
  return small(a, b) ? touches<std::int64_t>(mask, a, b) : touches<Wide>(mask, a, b);
}

}  // namespace hp
