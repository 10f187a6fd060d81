#include "support/brute_force_grid.h"

#include <tuple>

namespace hp::test {
namespace {

__extension__ typedef __int128 Wide;

// A fraction num/den with den > 0.
struct Frac {
  Wide num;
  Wide den;
};
bool less(Frac a, Frac b) { return a.num * b.den < b.num * a.den; }

// The open parameter interval where lo < p + t*d < hi, or `always`/`never` when d == 0.
struct Interval {
  bool never = false;
  bool always = false;
  Frac lo{0, 1};
  Frac hi{0, 1};
};

Interval axis(Wide p, Wide d, Wide lo, Wide hi) {
  Interval out;
  if (d == 0) {
    if (lo < p && p < hi) out.always = true;
    else out.never = true;
  } else if (d > 0) {
    out.lo = {lo - p, d};
    out.hi = {hi - p, d};
  } else {
    out.lo = {p - hi, -d};
    out.hi = {p - lo, -d};
  }
  return out;
}

bool meets_open_square(GridPoint a, GridPoint b, Wide x0, Wide y0) {
  const Wide s = kGridUnitsPerCell;
  const Interval ix = axis(a.x, Wide{b.x} - a.x, x0, x0 + s);
  const Interval iy = axis(a.y, Wide{b.y} - a.y, y0, y0 + s);
  if (ix.never || iy.never) return false;
  // Intersect (lo, hi) of both axes with [0, 1].
  Frac lo{-1, 1}, hi{2, 1};
  bool open_lo = true;  // the bound comes from an axis (open) or from [0, 1] (closed)
  bool open_hi = true;
  for (const Interval* i : {&ix, &iy}) {
    if (i->always) continue;
    if (less(lo, i->lo)) lo = i->lo;
    if (less(i->hi, hi)) hi = i->hi;
  }
  if (less(lo, Frac{0, 1})) {
    lo = {0, 1};
    open_lo = false;
  }
  if (less(Frac{1, 1}, hi)) {
    hi = {1, 1};
    open_hi = false;
  }
  if (open_lo || open_hi) return less(lo, hi);
  return !less(hi, lo);
}

// The closed segment against the closed square: p + t d within [lo, hi] on both axes for some t in [0, 1].
bool meets_closed_square(GridPoint a, GridPoint b, Wide x0, Wide y0) {
  const Wide s = kGridUnitsPerCell;
  Frac lo{0, 1}, hi{1, 1};
  for (const auto& [p, d, low] : {std::tuple<Wide, Wide, Wide>{a.x, Wide{b.x} - a.x, x0}, std::tuple<Wide, Wide, Wide>{a.y, Wide{b.y} - a.y, y0}}) {
    if (d == 0) {
      if (p < low || p > low + s) return false;
      continue;
    }
    const Frac enter = d > 0 ? Frac{low - p, d} : Frac{p - low - s, -d};
    const Frac leave = d > 0 ? Frac{low + s - p, d} : Frac{p - low, -d};
    if (less(lo, enter)) lo = enter;
    if (less(leave, hi)) hi = leave;
  }
  return !less(hi, lo);
}

}  // namespace

bool brute_force_touches(const CellMask& mask, GridPoint a, GridPoint b) {
  for (int r = 0; r < mask.rows(); ++r)
    for (int c = 0; c < mask.cols(); ++c)
      if (mask.blocked({r, c}) && meets_closed_square(a, b, Wide{c} * kGridUnitsPerCell, Wide{r} * kGridUnitsPerCell)) return true;
  return false;
}

bool brute_force_crosses(const CellMask& mask, GridPoint a, GridPoint b) {
  for (int r = 0; r < mask.rows(); ++r)
    for (int c = 0; c < mask.cols(); ++c)
      if (mask.blocked({r, c}) && meets_open_square(a, b, Wide{c} * kGridUnitsPerCell, Wide{r} * kGridUnitsPerCell))
        return true;
  return false;
}

}  // namespace hp::test
