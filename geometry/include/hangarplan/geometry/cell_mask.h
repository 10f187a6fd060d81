#pragma once
// A set of blocked grid cells and the exact test of a segment against their open interiors.

#include <cstdint>
#include <vector>

namespace hp {

// A cell by 0-based index: row 0 is the southmost row (y from 0 to one cell), col 0 the westmost.
struct Cell {
  int row = 0;
  int col = 0;
  friend bool operator==(Cell a, Cell b) { return a.row == b.row && a.col == b.col; }
};

// A point in exact fixed-point grid units: kGridUnitsPerCell units per cell side, origin at the
// south-west map corner. Lattice corners and cell centres are integers in these units, so the
// segment test below is exact for them (and for every multiple of 1/2^20 cell).
struct GridPoint {
  std::int64_t x = 0;
  std::int64_t y = 0;
  friend bool operator==(GridPoint a, GridPoint b) { return a.x == b.x && a.y == b.y; }
};
inline constexpr std::int64_t kGridUnitsPerCell = std::int64_t{1} << 20;

// A bit per cell (row-major), so that a city's layer rasters at 1 m take 12.5 MB per 100 km2 each.
// Writes to one mask are not safe from several threads at once, not even to different cells.
class CellMask {
 public:
  CellMask(int rows, int cols) : rows_(rows), cols_(cols), words_((static_cast<std::size_t>(rows) * cols + 63) / 64, 0) {}

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  bool in_map(Cell c) const { return c.row >= 0 && c.row < rows_ && c.col >= 0 && c.col < cols_; }
  bool blocked(Cell c) const {
    const std::size_t i = index(c);
    return (words_[i / 64] >> (i % 64)) & 1u;
  }
  void set_blocked(Cell c, bool b) {
    const std::size_t i = index(c);
    const std::uint64_t bit = std::uint64_t{1} << (i % 64);
    words_[i / 64] = b ? (words_[i / 64] | bit) : (words_[i / 64] & ~bit);
  }
  // Blocked cells among those with row in [row_lo, row_hi] and col in [col_lo, col_hi] (clamped).
  int count_blocked(int row_lo, int row_hi, int col_lo, int col_hi) const;
  int count_blocked() const { return count_blocked(0, rows_ - 1, 0, cols_ - 1); }
  // What a mask of that shape takes.
  static std::size_t bytes(int rows, int cols) { return (static_cast<std::size_t>(rows) * cols + 63) / 64 * sizeof(std::uint64_t); }

 private:
  std::size_t index(Cell c) const { return static_cast<std::size_t>(c.row) * cols_ + c.col; }
  int rows_;
  int cols_;
  std::vector<std::uint64_t> words_;
};

// True iff the closed segment a-b meets the open interior of a blocked cell. Touching a vertex,
// running along an edge (also between two blocked cells or on the map border) and passing between
// two blocked cells that share only a corner are free. A zero-length segment is blocked iff the point
// lies strictly inside a blocked cell. Cells outside the map are free. Exact: integer arithmetic only.
bool segment_crosses_blocked(const CellMask& mask, GridPoint a, GridPoint b);

// True iff the closed segment a-b meets a blocked cell's closed square: touching a corner or an edge
// counts. The rule for rasters of real obstacles, where a line between two blocked cells is no gap.
bool segment_touches_blocked(const CellMask& mask, GridPoint a, GridPoint b);

}  // namespace hp
