#include "hangarplan/planning/corridor.h"

#include <algorithm>

namespace hp {

Corridor make_corridor(const LayerSpace& space, Vec2 start, Vec2 goal, int padding_steps) {
  const Lattice& lattice = space.lattice();
  const Rect box = bounding_rect(start, goal);
  const LatticeIndex lo = lattice.cell_of(box.min);
  const LatticeIndex hi = lattice.cell_of(box.max);
  Corridor c;
  c.lo = {std::max(0, lo.i - padding_steps), std::max(0, lo.j - padding_steps)};
  c.hi = {std::min(lattice.nx, hi.i + 1 + padding_steps), std::min(lattice.ny, hi.j + 1 + padding_steps)};
  c.rect = {lattice.point(c.lo), lattice.point(c.hi)};
  c.rho = space.blocked_ratio(box);
  return c;
}

}  // namespace hp
