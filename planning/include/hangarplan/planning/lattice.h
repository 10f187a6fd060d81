#pragma once
// The regular lattice of points a layer's planners move on: origin + (i, j) * step_m for
// 0 <= i <= nx, 0 <= j <= ny. In grid mode these are the cell corners.

#include <cmath>
#include <cstdint>
#include <optional>

#include "hangarplan/geometry/vec.h"

namespace hp {

struct LatticeIndex {
  int i = 0;
  int j = 0;
  friend bool operator==(LatticeIndex a, LatticeIndex b) { return a.i == b.i && a.j == b.j; }
};

struct Lattice {
  Vec2 origin;
  double step_m = 1.0;
  int nx = 0;
  int ny = 0;

  Vec2 point(LatticeIndex k) const { return {origin.x + k.i * step_m, origin.y + k.j * step_m}; }
  bool contains(LatticeIndex k) const { return k.i >= 0 && k.i <= nx && k.j >= 0 && k.j <= ny; }
  // The index of p if p is exactly a lattice point.
  std::optional<LatticeIndex> index_of(Vec2 p) const {
    const double fi = (p.x - origin.x) / step_m;
    const double fj = (p.y - origin.y) / step_m;
    const LatticeIndex k{static_cast<int>(std::lround(fi)), static_cast<int>(std::lround(fj))};
    if (!contains(k) || !(point(k) == p)) return std::nullopt;
    return k;
  }
  // Lower-left corner of the lattice cell that holds p (clamped to the lattice).
  LatticeIndex cell_of(Vec2 p) const {
    const auto clamp = [](int v, int hi) { return v < 0 ? 0 : (v > hi ? hi : v); };
    return {clamp(static_cast<int>(std::floor((p.x - origin.x) / step_m)), nx - 1),
            clamp(static_cast<int>(std::floor((p.y - origin.y) / step_m)), ny - 1)};
  }
  std::int64_t key(LatticeIndex k) const { return static_cast<std::int64_t>(k.j) * (nx + 1) + k.i; }
};

}  // namespace hp
