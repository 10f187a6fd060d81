#pragma once
// The lattice planner: A* over the layer's lattice (each point joined to its eight neighbours where
// the unit move is free: lattice_moves.h), its path then pulled tight (path_shortcut.h). Not in the
// paper. It is deterministic (no seed), and complete: if the lattice joins the leg's ends it finds a
// path, else none exists on the lattice and the exact planner, which bends on the same lattice, would
// find none either. Its cost grows with the lattice points the search visits, not with a tree grown a
// lattice step at a time towards random samples and restarted for every path kept (IRRT): on legs of
// many kilometres over a lattice of metres, where IRRT spends most of its time finding the nearest
// node of a tree of hundreds of thousands, it is the fast choice, and its taut path the shorter.
//
// Costs are integers (an axis step 408, a diagonal 577: the diagonal's ratio to 2e-6), so that the
// search is exact and the same on every machine; the heuristic is the lattice's own octile distance
// to the goal's lattice points, which never overestimates.
//
// Its iteration is one expansion (as the exact planner's): a search that visits every point of a
// lattice of N points needs a budget of N, and the leg library gives it the exact planner's budget.
// A thread that has solved keeps 5 bytes per lattice point (of the largest lattice it searched) for
// its next solve, and 4 more per point a search reached; solves on several threads at once each use
// their own.

#include "hangarplan/planning/local_planner.h"

namespace hp {

class LatticePlanner final : public LocalPlanner {
 public:
  explicit LatticePlanner(const LayerSpace& space) : space_(space) {}
  std::string_view name() const override { return "lattice"; }
  LegSolution solve(const LegQuery& query, const Termination& termination) override;
  void clear() override {}
  // What a thread keeps for its solves, over a lattice of that many points.
  static std::size_t solve_bytes(std::int64_t points) { return 9 * static_cast<std::size_t>(points); }

 private:
  const LayerSpace& space_;
};

}  // namespace hp
