#pragma once
// A layer whose only obstacle is the open interior of one axis-aligned rectangle, at every altitude,
// with its own exact segment test: a world that is neither the grid nor a mesh, for the tests. The
// map spans x -1000..3000 m, y -1000..1000 m, on a lattice of 100 m.

#include <algorithm>

#include "hangarplan/planning/layer_space.h"

namespace hp::test {

// The open interior of one axis-aligned rectangle is the only obstacle, at every altitude.
class BoxLayer final : public LayerSpace {
 public:
  BoxLayer(double altitude_m, Rect box) : altitude_m_(altitude_m), box_(box) {
    lattice_.origin = {-1000.0, -1000.0};
    lattice_.step_m = 100.0;
    lattice_.nx = 40;
    lattice_.ny = 20;
  }
  double altitude_m() const override { return altitude_m_; }
  Rect bounds() const override { return {{-1000.0, -1000.0}, {3000.0, 1000.0}}; }
  const Lattice& lattice() const override { return lattice_; }
  bool segment_free(Vec2 a, Vec2 b) const override {
    // The segment meets the open box iff the open parameter intervals of both axes overlap [0, 1].
    double lo = -1e300, hi = 1e300;
    for (int axis = 0; axis < 2; ++axis) {
      const double p = axis ? a.y : a.x, d = axis ? b.y - a.y : b.x - a.x;
      const double min = axis ? box_.min.y : box_.min.x, max = axis ? box_.max.y : box_.max.x;
      if (d == 0.0) {
        if (!(min < p && p < max)) return true;
        continue;
      }
      const double t0 = (min - p) / d, t1 = (max - p) / d;
      lo = std::max(lo, std::min(t0, t1));
      hi = std::min(hi, std::max(t0, t1));
    }
    return !(lo < hi && lo < 1.0 && hi > 0.0);
  }
  double blocked_ratio(const Rect& r) const override {
    int cells = 0, blocked = 0;
    for (int j = 0; j < lattice_.ny; ++j)
      for (int i = 0; i < lattice_.nx; ++i) {
        const Vec2 c = lattice_.point({i, j}) + Vec2{50.0, 50.0};
        if (c.x < r.min.x || c.x > r.max.x || c.y < r.min.y || c.y > r.max.y) continue;
        ++cells;
        blocked += lattice_cell_blocked({i, j});
      }
    return cells ? static_cast<double>(blocked) / cells : 0.0;
  }
  bool lattice_cell_blocked(LatticeIndex k) const override {
    const Vec2 lo = lattice_.point(k), hi = lo + Vec2{100.0, 100.0};
    return lo.x < box_.max.x && hi.x > box_.min.x && lo.y < box_.max.y && hi.y > box_.min.y;
  }

 private:
  double altitude_m_;
  Rect box_;
  Lattice lattice_;
};

}  // namespace hp::test
