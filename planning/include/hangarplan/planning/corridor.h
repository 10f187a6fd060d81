#pragma once
// The region a sampling planner draws from for one leg (DESIGN.md item 8): the bounding box of start
// and goal, padded by some lattice steps and clamped to the lattice, with the box's blocked ratio.

#include "hangarplan/planning/layer_space.h"

namespace hp {

struct Corridor {
  LatticeIndex lo;  // sampling range of lattice indices, inclusive
  LatticeIndex hi;
  Rect rect;        // the same range in metres
  double rho = 0.0; // blocked ratio of the unpadded start-goal box
};

Corridor make_corridor(const LayerSpace& space, Vec2 start, Vec2 goal, int padding_steps);

}  // namespace hp
