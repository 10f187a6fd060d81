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

// The mask seen from a shifted origin: the tests translate a segment by whole cells so that its
// first end lies in cell (0, 0), which keeps the coordinates of any segment shorter than 2^10 cells
// small enough for 64-bit products wherever it lies on the map.
struct ShiftedMask {
  const CellMask& mask;
  std::int64_t col0 = 0, row0 = 0;  // the cell that is (0, 0) in the shifted frame
  std::int64_t first_col() const { return -col0; }
  std::int64_t last_col() const { return mask.cols() - 1 - col0; }
};

// Any blocked cell in column col, rows [row_lo, row_hi] (shifted, unclamped)?
template <class Int>
bool column_blocked(const ShiftedMask& view, Int col, Int row_lo, Int row_hi) {
  const Int c = col + view.col0;
  if (c < 0 || c >= view.mask.cols()) return false;
  const int lo = static_cast<int>(std::max<Int>(row_lo + view.row0, 0));
  const int hi = static_cast<int>(std::min<Int>(row_hi + view.row0, view.mask.rows() - 1));
  for (int r = lo; r <= hi; ++r)
    if (view.mask.blocked({r, static_cast<int>(c)})) return true;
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
bool crosses(const ShiftedMask& mask, GridPoint a, GridPoint b) {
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
  const Int col_first = std::max<Int>(floor_div<Int>(a.x, S), mask.first_col());
  const Int col_last = std::min<Int>(ceil_div<Int>(b.x, S) - 1, mask.last_col());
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
bool touches(const ShiftedMask& mask, GridPoint a, GridPoint b) {
  const Int S = kGridUnitsPerCell;
  const auto [dx, dy] = order_west_to_east<Int>(a, b);
  // Cells [lo, hi] touched by the closed interval [v0, v1] (scaled by `scale`): a value on a line
  // between two cells touches both.
  auto range = [](Int v0, Int v1, Int scale) {
    const Int lo = floor_div<Int>(v0, scale) - (v0 % scale == 0 ? 1 : 0);
    return std::make_pair(lo, floor_div<Int>(v1, scale));
  };
  const auto [col_lo, col_hi] = range(a.x, b.x, S);
  for (Int col = std::max<Int>(col_lo, mask.first_col()); col <= std::min<Int>(col_hi, mask.last_col()); ++col) {
    const auto [ya, yb] = dx == 0 ? std::pair<Int, Int>{std::min(a.y, b.y), std::max(a.y, b.y)} : column_y_span<Int>(a, b, dx, dy, col);
    const Int scale = dx == 0 ? S : S * dx;
    const auto [row_lo, row_hi] = range(ya, yb, scale);
    if (column_blocked<Int>(mask, col, row_lo, row_hi)) return true;
  }
  return false;
}

constexpr std::int64_t kSmall = std::int64_t{1} << 30;

// The segment moved by whole cells so that a lies in cell (0, 0), and the shifted mask to test it on.
struct Shifted {
  ShiftedMask view;
  GridPoint a, b;
};
Shifted shift_to_first_end(const CellMask& mask, GridPoint a, GridPoint b) {
  const std::int64_t col0 = floor_div<std::int64_t>(a.x, kGridUnitsPerCell), row0 = floor_div<std::int64_t>(a.y, kGridUnitsPerCell);
  const std::int64_t ox = col0 * kGridUnitsPerCell, oy = row0 * kGridUnitsPerCell;
  return {{mask, col0, row0}, {a.x - ox, a.y - oy}, {b.x - ox, b.y - oy}};
}

// 64-bit arithmetic suffices when every coordinate is below 2^30 in magnitude (products of two
// differences stay below 2^62, and S * dx too); it is several times faster than 128-bit division.
// Shifted, a segment qualifies when it is shorter than some 2^10 - 1 cells along each axis; the shift
// itself cannot overflow for ends within 2^62 of the origin, and longer or farther ones stay 128-bit.
bool small(GridPoint a, GridPoint b) {
  return std::abs(a.x) < kSmall && std::abs(a.y) < kSmall && std::abs(b.x) < kSmall && std::abs(b.y) < kSmall;
}
constexpr std::int64_t kShiftable = std::int64_t{1} << 62;
bool shiftable(GridPoint a, GridPoint b) {
  return std::abs(a.x) < kShiftable && std::abs(a.y) < kShiftable && std::abs(b.x) < kShiftable && std::abs(b.y) < kShiftable;
}

template <bool (*Test64)(const ShiftedMask&, GridPoint, GridPoint), bool (*TestWide)(const ShiftedMask&, GridPoint, GridPoint)>
bool exact_test(const CellMask& mask, GridPoint a, GridPoint b) {
  if (shiftable(a, b)) {
    const Shifted s = shift_to_first_end(mask, a, b);
    if (small(s.a, s.b)) return Test64(s.view, s.a, s.b);
  }
  return TestWide(ShiftedMask{mask}, a, b);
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
  return exact_test<crosses<std::int64_t>, crosses<Wide>>(mask, a, b);
}

bool segment_touches_blocked(const CellMask& mask, GridPoint a, GridPoint b) {
  return exact_test<touches<std::int64_t>, touches<Wide>>(mask, a, b);
}

}  // namespace hp
