#pragma once
// The exact shortest path of a leg: the Euclidean shortest path that avoids the obstacles' open
// interiors. With obstacles that are unions of lattice cells (the grid world) the shortest path is a
// polyline that bends only at corners of blocked cells, so A* over the visibility graph of those
// corners is exact. Two steps keep it small:
//   1. an upper bound U from Theta* on the lattice (a feasible any-angle path), pulled taut;
//   2. only corners p with |p - start| + |p - goal| <= U can be on a path no longer than U (an
//      ellipse), and visibility edges are tested lazily, when A* relaxes them.
// Memory is linear in the lattice points (one index per point); no edge list is ever stored.
// In mesh mode, where obstacles are not cells, the answer is the shortest path bending at corners of
// blocked lattice cells: a tight upper bound, not the exact continuous optimum.

#include "hangarplan/planning/local_planner.h"

namespace hp {

class OptimalPlanner final : public LocalPlanner {
 public:
  explicit OptimalPlanner(const LayerSpace& space) : space_(space) {}
  std::string_view name() const override { return "optimal"; }
  LegSolution solve(const LegQuery& query, const Termination& termination) override;
  void clear() override {}

  // Step 1 alone: the shortest 8-connected lattice path, or with any_angle the Theta* path over the
  // lattice (a feasible path that may cut across cells; not optimal).
  LegSolution lattice_path(const LegQuery& query, const Termination& termination, bool any_angle = false) const;

  // Step 2 alone: the shortest path no longer than `bound` (a solved path of the query, e.g. another
  // planner's), or `bound` itself if none is shorter or the termination stops the search first. Its
  // cost grows with the ellipse of the bound's length: small for a path close to the straight line.
  LegSolution shortest_within(const LegQuery& query, LegSolution bound, const Termination& termination) const;
  // How many lattice points the ellipse of a path of bound_m between the query's ends holds: each step
  // of shortest_within visits up to that many.
  double ellipse_points(const LegQuery& query, double bound_m) const;

 private:
  const LayerSpace& space_;
};

}  // namespace hp
