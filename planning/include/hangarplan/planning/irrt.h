#pragma once
// IRRT, the paper's improved RRT, with the decisions of DESIGN.md items 6-9:
// - goal probability from the corridor's blocked ratio rho (0.3 / 0.2 / 0.1 at rho >= 0.3 / 0.2 / less);
// - uniform lattice samples in the start-goal bounding box padded by `padding_steps`, clamped to bounds;
// - expansion to the one of the eight lattice neighbours of q_near whose unit direction best matches
//   q_rand - q_near (first in E, NE, N, NW, W, SW, S, SE order on ties); a point off the lattice (a
//   hangar) expands to the corners of its lattice cell; every new edge is collision-checked;
// - best parent by cost-to-come among tree nodes within Chebyshev radius `neighbourhood_steps`
//   (5x5 minus centre = 24 cells), then rewiring of those neighbours with the cost change propagated
//   to their descendants; a q_new already in the tree is skipped;
// - within goal_threshold_steps of the goal a direct connection is tried; on success the path is
//   stored and the tree restarts; the answer is the shortest stored path;
// - not in the paper: when the tree has not grown for `widen_after_steps` iterations in a row (it fills
//   what it can reach of the sampling rectangle, and the way on leaves it: a wall across the box, a
//   building on a slope), the padding doubles, up to the whole map. Without it IRRT answered "no path"
//   where the exact planner flew one; a search that keeps growing never widens, so the paper's
//   results stay as they were.

#include "hangarplan/planning/local_planner.h"

namespace hp {

struct IrrtParams {
  int paths = 6;                       // stored paths (tree restarts) before the planner stops
  bool shortcut = true;                // extra step, not in the paper: shortcut the best path, then pull it tight (path_shortcut.h)
  double goal_threshold_steps = 1.0;   // d_threshold in lattice steps (paper: 2 km = 1 cell)
  int neighbourhood_steps = 2;         // Chebyshev radius of parent search and rewiring
  int padding_steps = 2;               // sampling rectangle padding
  std::size_t widen_after_steps = 2000;  // iterations without a new node before the padding doubles
  double goal_probability_low = 0.1;   // rho < rho_mid
  double goal_probability_mid = 0.2;   // rho_mid <= rho < rho_high
  double goal_probability_high = 0.3;  // rho >= rho_high
  double rho_mid = 0.2;
  double rho_high = 0.3;
};

class SearchTree;

class Irrt final : public LocalPlanner {
 public:
  Irrt(const LayerSpace& space, IrrtParams params = {});
  ~Irrt() override;

  // "irrt" with the shortcut and tightening step, "irrt-paper" without: the paper's algorithm as published.
  std::string_view name() const override { return params_.shortcut ? "irrt" : "irrt-paper"; }
  LegSolution solve(const LegQuery& query, const Termination& termination) override;
  void clear() override;

  double goal_probability(double rho) const;

 private:
  const LayerSpace& space_;
  IrrtParams params_;
  std::unique_ptr<SearchTree> tree_;
};

}  // namespace hp
