#include "hangarplan/geometry/cell_mask.h"

#include <algorithm>
#include <bit>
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

// A y value of the segment scaled by dx (so an integer), as q * scale + r with 0 <= r < scale and
// scale = S * dx: q is the row it lies in (its floor), r == 0 on a row line.
template <class Int>
struct RowValue {
  Int q, r;
  friend bool operator<(RowValue a, RowValue b) { return a.q != b.q ? a.q < b.q : a.r < b.r; }
  Int ceil() const { return q + (r != 0 ? 1 : 0); }
};

// The columns a segment with dx > 0 spans, west to east from col_begin: for each, its y values at
// the two ends of the column's x-range clipped to the segment, (lowest, highest). One division sets
// it up (in Init, which must hold a coordinate times dx); each column after costs additions in Int,
// which must hold S * dx twice over, so that a long segment is walked without dividing at all.
template <class Int, class Init>
class ColumnWalk {
 public:
  ColumnWalk(GridPoint a, GridPoint b, Int dx, Int dy, Int col_begin)
      : ax_(a.x), bx_(b.x), scale_(Int{kGridUnitsPerCell} * dx), col_(col_begin) {
    const Int S = kGridUnitsPerCell;
    step_.q = floor_div<Int>(dy, dx);
    step_.r = (dy - step_.q * dx) * S;
    const Int qa = floor_div<Int>(a.y, S), qb = floor_div<Int>(b.y, S);
    at_a_ = {qa, (Int{a.y} - qa * S) * dx};
    at_b_ = {qb, (Int{b.y} - qb * S) * dx};
    const Init y = Init{a.y} * Init{dx} + (Init{col_begin} * Init{S} - Init{a.x}) * Init{dy};
    const Init q = floor_div<Init>(y, Init{scale_});
    line_ = {static_cast<Int>(q), static_cast<Int>(y - q * Init{scale_})};
  }
  // The span of the next column (col_begin first).
  std::pair<RowValue<Int>, RowValue<Int>> next() {
    const Int S = kGridUnitsPerCell;
    const RowValue<Int> lo = col_ * S <= ax_ ? at_a_ : line_;
    line_.q += step_.q;
    line_.r += step_.r;
    if (line_.r >= scale_) {
      line_.r -= scale_;
      ++line_.q;
    }
    ++col_;
    const RowValue<Int> hi = col_ * S >= bx_ ? at_b_ : line_;
    return hi < lo ? std::pair{hi, lo} : std::pair{lo, hi};
  }

 private:
  Int ax_, bx_, scale_, col_;
  RowValue<Int> step_{}, at_a_{}, at_b_{}, line_{};  // line_: the value at x = col_ * S
};

// The test with the walk's state in Int and its set-up in Init (see ColumnWalk).
template <class Int, class Init>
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
  // candidates.
  const Int col_first = std::max<Int>(floor_div<Int>(a.x, S), mask.first_col());
  const Int col_last = std::min<Int>(ceil_div<Int>(b.x, S) - 1, mask.last_col());
  if (dy == 0) {
    if (a.y % S == 0) return false;  // runs along a horizontal grid line
    const Int row = floor_div<Int>(a.y, S);
    for (Int col = col_first; col <= col_last; ++col)
      if (column_blocked<Int>(mask, col, row, row)) return true;
    return false;
  }
  if (col_first > col_last) return false;
  ColumnWalk<Int, Init> walk(a, b, dx, dy, col_first);
  for (Int col = col_first; col <= col_last; ++col) {
    const auto [ya, yb] = walk.next();
    if (column_blocked<Int>(mask, col, ya.q, yb.ceil() - 1)) return true;
  }
  return false;
}

// The closed-cell walk: every cell whose closed square the segment meets. A value on a line between
// two cells touches both.
template <class Int, class Init>
bool touches(const ShiftedMask& mask, GridPoint a, GridPoint b) {
  const Int S = kGridUnitsPerCell;
  const auto [dx, dy] = order_west_to_east<Int>(a, b);
  const Int col_lo = std::max<Int>(floor_div<Int>(a.x, S) - (a.x % S == 0 ? 1 : 0), mask.first_col());
  const Int col_hi = std::min<Int>(floor_div<Int>(b.x, S), mask.last_col());
  if (col_lo > col_hi) return false;
  if (dx == 0) {
    const Int y_lo = std::min(a.y, b.y), y_hi = std::max(a.y, b.y);
    const Int row_lo = floor_div<Int>(y_lo, S) - (y_lo % S == 0 ? 1 : 0), row_hi = floor_div<Int>(y_hi, S);
    for (Int col = col_lo; col <= col_hi; ++col)
      if (column_blocked<Int>(mask, col, row_lo, row_hi)) return true;
    return false;
  }
  ColumnWalk<Int, Init> walk(a, b, dx, dy, col_lo);
  for (Int col = col_lo; col <= col_hi; ++col) {
    const auto [ya, yb] = walk.next();
    if (column_blocked<Int>(mask, col, ya.q - (ya.r == 0 ? 1 : 0), yb.q)) return true;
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

// 64-bit arithmetic throughout suffices when every coordinate is below 2^30 in magnitude (products
// of two differences stay below 2^62); below 2^41 the walk stays 64-bit (S * dx below 2^62) and only
// its set-up is 128-bit; beyond, all of it. Shifted to its first end's cell, a segment shorter than
// some 2^10 cells takes the first way, one shorter than 2^21 cells (10 000 km at 5 m) the second,
// wherever it lies; the shift itself cannot overflow for ends within 2^62 of the origin.
bool below(GridPoint a, GridPoint b, std::int64_t limit) {
  return std::abs(a.x) < limit && std::abs(a.y) < limit && std::abs(b.x) < limit && std::abs(b.y) < limit;
}
constexpr std::int64_t kWalk64 = std::int64_t{1} << 41;
constexpr std::int64_t kShiftable = std::int64_t{1} << 62;

using Test = bool (*)(const ShiftedMask&, GridPoint, GridPoint);

template <Test Small, Test Walk64, Test Wide128>
bool exact_test(const CellMask& mask, GridPoint a, GridPoint b) {
  if (below(a, b, kShiftable)) {
    const Shifted s = shift_to_first_end(mask, a, b);
    if (below(s.a, s.b, kSmall)) return Small(s.view, s.a, s.b);
    if (below(s.a, s.b, kWalk64)) return Walk64(s.view, s.a, s.b);
  }
  return Wide128(ShiftedMask{mask}, a, b);
}

}  // namespace

int CellMask::count_blocked(int row_lo, int row_hi, int col_lo, int col_hi) const {
  row_lo = std::max(row_lo, 0);
  col_lo = std::max(col_lo, 0);
  row_hi = std::min(row_hi, rows_ - 1);
  col_hi = std::min(col_hi, cols_ - 1);
  if (col_lo > col_hi) return 0;
  int n = 0;
  for (int r = row_lo; r <= row_hi; ++r) {
    // The bits first..last of the row, a word at a time.
    const std::size_t first = index({r, col_lo}), last = index({r, col_hi});
    for (std::size_t w = first / 64; w <= last / 64; ++w) {
      std::uint64_t word = words_[w];
      if (w == first / 64) word &= ~std::uint64_t{0} << (first % 64);
      if (w == last / 64 && last % 64 != 63) word &= (std::uint64_t{1} << (last % 64 + 1)) - 1;
      n += std::popcount(word);
    }
  }
  return n;
}

bool segment_crosses_blocked(const CellMask& mask, GridPoint a, GridPoint b) {
  return exact_test<crosses<std::int64_t, std::int64_t>, crosses<std::int64_t, Wide>, crosses<Wide, Wide>>(mask, a, b);
}

bool segment_touches_blocked(const CellMask& mask, GridPoint a, GridPoint b) {
  return exact_test<touches<std::int64_t, std::int64_t>, touches<std::int64_t, Wide>, touches<Wide, Wide>>(mask, a, b);
}

}  // namespace hp
