#pragma once
// The whole run over a grid scenario: world and hangars, the mission pipeline for every mission,
// and the independent re-check of every leg (collision and range).

#include <optional>
#include <vector>

#include "grid_setup.h"
#include "hangarplan/planning/mission_planner.h"
#include "scenario.h"

namespace hp {

struct GridPlanOptions {
  std::optional<std::uint64_t> seed;  // overrides the scenario's
};

struct GridPlan {
  GridSetup setup;
  std::vector<MissionOutcome> outcomes;  // parallel to Scenario::missions
  std::uint64_t seed = 0;
  bool all_planned() const;
};

GridPlan plan_grid_scenario(const Scenario& scenario, const GridPlanOptions& options);

// Re-checks a planned mission against the world: every segment by the exact cell-interior rule at
// its altitude, every leg against the range. Returns what is wrong, or nothing.
std::optional<std::string> recheck_mission(const GridWorld& world, const MissionPlan& plan, double range_m);

}  // namespace hp
