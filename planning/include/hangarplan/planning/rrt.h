#pragma once
// The baselines of the paper's Table 5: RRT (LaValle 1998) and RRT* (Karaman & Frazzoli 2011) on
// continuous samples, under the same LayerSpace, collision rule, sampling rectangle and budget
// policy as IRRT (stored paths with a tree restart after each, iteration budget, time cap), so that
// the comparison is fair.

#include "hangarplan/planning/local_planner.h"

namespace hp {

struct RrtParams {
  int paths = 6;                      // stored paths (tree restarts), as IRRT
  double step_steps = 1.0;            // steering step in lattice steps (2 km on the paper's grid)
  double goal_bias = 0.05;            // probability of sampling the goal
  double goal_threshold_steps = 1.0;  // direct connection to the goal within this distance, as IRRT
  int padding_steps = 2;              // sampling rectangle, as IRRT
  // RRT* only: rewiring radius min(gamma sqrt(ln n / n), rewire_max_steps), gamma from the free
  // area of the sampling rectangle: gamma = gamma_factor * 2 sqrt(1.5 * area_free / pi) (the
  // asymptotic-optimality bound for d = 2 times a safety factor).
  double gamma_factor = 1.1;
  double rewire_max_steps = 3.0;
};

class Rrt final : public LocalPlanner {
 public:
  // star = false: RRT; star = true: RRT* (best parent in the ball, rewiring).
  Rrt(const LayerSpace& space, bool star, RrtParams params = {});
  std::string_view name() const override { return star_ ? "rrtstar" : "rrt"; }
  LegSolution solve(const LegQuery& query, const Termination& termination) override;
  void clear() override {}

 private:
  const LayerSpace& space_;
  bool star_;
  RrtParams params_;
};

}  // namespace hp
