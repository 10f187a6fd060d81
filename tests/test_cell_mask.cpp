#include <catch2/catch.hpp>

#include "hangarplan/geometry/cell_mask.h"
#include "hangarplan/geometry/rng.h"
#include "support/brute_force_grid.h"

using namespace hp;

namespace {

constexpr std::int64_t U = kGridUnitsPerCell;
// A point in cell units (multiples of a half cell are exact).
GridPoint at(double x, double y) { return {static_cast<std::int64_t>(x * U), static_cast<std::int64_t>(y * U)}; }

CellMask mask_with(int rows, int cols, std::initializer_list<Cell> blocked) {
  CellMask m(rows, cols);
  for (Cell c : blocked) m.set_blocked(c, true);
  return m;
}

}  // namespace

TEST_CASE("a segment through the middle of a blocked cell is blocked", "[cell_mask]") {
  const CellMask m = mask_with(3, 3, {{1, 1}});
  CHECK(segment_crosses_blocked(m, at(0.5, 1.5), at(2.5, 1.5)));
  CHECK(segment_crosses_blocked(m, at(1.5, 0.5), at(1.5, 2.5)));
  CHECK(segment_crosses_blocked(m, at(0, 0), at(3, 3)));  // the diagonal through its interior
}

TEST_CASE("touching a vertex of a blocked cell is free", "[cell_mask]") {
  const CellMask m = mask_with(3, 3, {{1, 1}});
  CHECK_FALSE(segment_crosses_blocked(m, at(0, 2), at(1, 1)));  // ends on the corner (1, 1)
  CHECK_FALSE(segment_crosses_blocked(m, at(1, 3), at(3, 1)));  // anti-diagonal through the corner (2, 2)
  CHECK(segment_crosses_blocked(m, at(0, 3), at(3, 0)));        // the other anti-diagonal: through the centre
  CHECK_FALSE(segment_crosses_blocked(m, at(0, 2), at(2, 0)));  // through the corner (1, 1) only
  CHECK(segment_crosses_blocked(m, at(0, 0.5), at(2, 2.5)));     // enters through the left edge
}

TEST_CASE("running along an edge is free, also between two blocked cells and on the border", "[cell_mask]") {
  const CellMask m = mask_with(3, 3, {{1, 0}, {1, 1}, {0, 1}, {2, 1}});
  CHECK_FALSE(segment_crosses_blocked(m, at(0, 1), at(3, 1)));  // edge under the blocked row
  CHECK_FALSE(segment_crosses_blocked(m, at(1, 0), at(1, 3)));  // vertical line between blocked columns
  CHECK_FALSE(segment_crosses_blocked(m, at(0, 0), at(0, 3)));  // the map border
  CHECK_FALSE(segment_crosses_blocked(m, at(2, 1), at(2, 2)));  // one edge of a blocked cell
}

TEST_CASE("passing diagonally between two blocked cells that share only a corner is free", "[cell_mask]") {
  const CellMask m = mask_with(2, 2, {{0, 0}, {1, 1}});
  CHECK_FALSE(segment_crosses_blocked(m, at(0, 2), at(2, 0)));
  CHECK_FALSE(segment_crosses_blocked(m, at(0.5, 1.5), at(1.5, 0.5)));  // centre to centre of the free cells
  CHECK(segment_crosses_blocked(m, at(0, 0), at(2, 2)));
}

TEST_CASE("a segment that cuts a blocked cell by a hair is blocked", "[cell_mask]") {
  const CellMask m = mask_with(3, 3, {{1, 1}});
  // From just left of the corner (1, 2) to below-right: enters the cell's interior by 1 unit.
  CHECK(segment_crosses_blocked(m, {U - 1, 2 * U + 1}, {U + 2, 2 * U - 2}));
  // The same offset to the outside misses the cell.
  CHECK_FALSE(segment_crosses_blocked(m, {U - 1, 2 * U + 1}, {U + 1, 2 * U + 3}));
  // A long, shallow segment that dips one unit into the top of the cell.
  CHECK(segment_crosses_blocked(m, {0, 2 * U + 1}, {3 * U, 2 * U - 2}));
  CHECK_FALSE(segment_crosses_blocked(m, {0, 2 * U + 1}, {3 * U, 2 * U}));  // ends on the top edge line
}

TEST_CASE("long segments over a large map", "[cell_mask]") {
  CellMask m(500, 500);
  m.set_blocked({250, 333}, true);
  // From (0,0) to (500,375) passes y = 0.75x; at x in (333,334), y in (249.75, 250.5): hits row 250.
  CHECK(segment_crosses_blocked(m, at(0, 0), at(500, 375)));
  CHECK_FALSE(segment_crosses_blocked(m, at(0, 0), at(500, 500)));
  CHECK_FALSE(segment_crosses_blocked(m, at(333, 0), at(333, 500)));
  CHECK(segment_crosses_blocked(m, at(333.5, 0), at(333.5, 500)));
}

TEST_CASE("zero-length segments are blocked only strictly inside a blocked cell", "[cell_mask]") {
  const CellMask m = mask_with(2, 2, {{0, 0}});
  CHECK(segment_crosses_blocked(m, at(0.5, 0.5), at(0.5, 0.5)));
  CHECK_FALSE(segment_crosses_blocked(m, at(1, 0.5), at(1, 0.5)));
  CHECK_FALSE(segment_crosses_blocked(m, at(1.5, 1.5), at(1.5, 1.5)));
}

TEST_CASE("points outside the map see only the map's blocked cells", "[cell_mask]") {
  const CellMask m = mask_with(2, 2, {{0, 0}});
  CHECK(segment_crosses_blocked(m, at(-1, 0.5), at(3, 0.5)));
  CHECK_FALSE(segment_crosses_blocked(m, at(-1, -1), at(3, -1)));
}

TEST_CASE("the cell walk agrees with per-cell rational clipping on random segments", "[cell_mask][property]") {
  Rng rng(12345);
  for (int round = 0; round < 40; ++round) {
    const int rows = 1 + static_cast<int>(rng.below(12));
    const int cols = 1 + static_cast<int>(rng.below(12));
    CellMask m(rows, cols);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) m.set_blocked({r, c}, rng.uniform() < 0.35);
    for (int k = 0; k < 300; ++k) {
      // Half the segments on the half-cell lattice (corners, centres, edge midpoints), half anywhere.
      const bool lattice = k % 2 == 0;
      auto coordinate = [&](int n) {
        return lattice ? static_cast<std::int64_t>(rng.between(-1, 2 * n + 1)) * (U / 2)
                       : rng.between(-U, (n + 1) * U);
      };
      const GridPoint a{coordinate(cols), coordinate(rows)};
      const GridPoint b{coordinate(cols), coordinate(rows)};
      INFO("a = (" << a.x << ", " << a.y << "), b = (" << b.x << ", " << b.y << ")");
      REQUIRE(segment_crosses_blocked(m, a, b) == test::brute_force_crosses(m, a, b));
      REQUIRE(segment_touches_blocked(m, a, b) == test::brute_force_touches(m, a, b));
    }
  }
}

// Far from the origin and over more than 2^10 cells: the segment test shifts a segment to its first
// end's cell for 64-bit arithmetic, and sets a longer one's walk up in 128 bits; all must follow the rule.
TEST_CASE("the cell walk agrees with rational clipping on a large map, near and far, short and long", "[cell_mask][property]") {
  Rng rng(2026);
  const int n = 3000;
  CellMask m(n, n);
  std::vector<Cell> blocked;
  for (int k = 0; k < 400; ++k) {
    const Cell c{static_cast<int>(rng.below(n)), static_cast<int>(rng.below(n))};
    for (int dr = 0; dr < 3; ++dr)
      for (int dc = 0; dc < 3; ++dc)
        if (m.in_map({c.row + dr, c.col + dc})) m.set_blocked({c.row + dr, c.col + dc}, true);
  }
  int long_ones = 0, far_ones = 0;
  for (int k = 0; k < 3000; ++k) {
    const double span = k % 3 == 0 ? 2000.0 : k % 3 == 1 ? 40.0 : 3.0;  // cells
    const GridPoint a{rng.between(0, n * U), rng.between(0, n * U)};
    auto offset = [&] { return static_cast<std::int64_t>((rng.uniform() * 2.0 - 1.0) * span * U); };
    GridPoint b{a.x + offset(), a.y + offset()};
    if (k % 2 == 0) b = {b.x - b.x % (U / 2), b.y - b.y % (U / 2)};  // on the half-cell lattice
    long_ones += std::abs(b.x - a.x) >= (std::int64_t{1} << 30) - U || std::abs(b.y - a.y) >= (std::int64_t{1} << 30) - U;
    far_ones += a.x >= (std::int64_t{1} << 30) || a.y >= (std::int64_t{1} << 30);
    INFO("a = (" << a.x << ", " << a.y << "), b = (" << b.x << ", " << b.y << ")");
    REQUIRE(segment_crosses_blocked(m, a, b) == test::brute_force_crosses(m, a, b));
    REQUIRE(segment_touches_blocked(m, a, b) == test::brute_force_touches(m, a, b));
  }
  CHECK(long_ones > 100);
  CHECK(far_ones > 1000);
}

// Ends beyond 2^62 units (2^42 cells) are not shifted: the walk runs in 128 bits from the start.
TEST_CASE("the cell walk agrees with rational clipping from ends far off the map", "[cell_mask][property]") {
  Rng rng(7);
  CellMask m(12, 12);
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 12; ++c) m.set_blocked({r, c}, rng.uniform() < 0.3);
  const std::int64_t far = std::int64_t{1} << 62;
  for (int k = 0; k < 400; ++k) {
    const GridPoint inside{rng.between(-U, 13 * U), rng.between(-U, 13 * U)};
    const std::int64_t off = far + static_cast<std::int64_t>(rng.below(1u << 30));
    const GridPoint outside = k % 4 == 0 ? GridPoint{-off, inside.y} : k % 4 == 1 ? GridPoint{inside.x, off} : k % 4 == 2 ? GridPoint{off, -off} : GridPoint{-off, off / 3};
    const GridPoint a = k % 2 ? inside : outside, b = k % 2 ? outside : inside;
    INFO("a = (" << a.x << ", " << a.y << "), b = (" << b.x << ", " << b.y << ")");
    REQUIRE(segment_crosses_blocked(m, a, b) == test::brute_force_crosses(m, a, b));
    REQUIRE(segment_touches_blocked(m, a, b) == test::brute_force_touches(m, a, b));
  }
}

TEST_CASE("count_blocked counts within the clamped rectangle", "[cell_mask]") {
  const CellMask m = mask_with(3, 3, {{0, 0}, {1, 1}, {2, 2}});
  CHECK(m.count_blocked() == 3);
  CHECK(m.count_blocked(0, 1, 0, 1) == 2);
  CHECK(m.count_blocked(-5, 0, -5, 10) == 1);
}
