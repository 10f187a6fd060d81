#pragma once
// The whole run over a grid scenario, in the pipeline order of DESIGN.md: world and hangars, A* per
// mission (coarse), priority and layer, fine planning at that layer with re-plans, the independent
// re-check of every leg (collision and range), then the charging schedule.

#include <optional>
#include <string>
#include <vector>

#include "grid_setup.h"
#include "hangarplan/charging/timeline.h"
#include "hangarplan/planning/altitude_assignment.h"
#include "hangarplan/planning/mission_planner.h"
#include "scenario.h"

namespace hp {

struct GridPlanOptions {
  std::optional<std::uint64_t> seed;     // overrides the scenario's
  std::optional<std::string> strategy;   // overrides the scenario's charging strategy
  std::optional<std::string> planner;    // overrides the scenario's local planner
};

struct MissionResult {
  std::optional<std::vector<int>> coarse_sequence;  // A* on straight-line costs
  std::optional<Priority> priority;                 // for missions with a coarse sequence
  bool layer_pinned = false;
  MissionOutcome outcome;                           // the fine plan, or why there is none
  std::optional<Schedule> schedule;
};

struct GridPlan {
  GridSetup setup;
  std::vector<MissionResult> missions;  // parallel to Scenario::missions
  std::uint64_t seed = 0;
  ChargingStrategy strategy;
  EnergyModel energy;
  bool all_planned() const;
};

GridPlan plan_grid_scenario(const Scenario& scenario, const GridPlanOptions& options);

// Re-checks a planned mission against the world: every segment by the exact cell-interior rule at
// its altitude, every leg against the range. Returns what is wrong, or nothing.
std::optional<std::string> recheck_mission(const GridWorld& world, const MissionPlan& plan, double range_m);

// The leg lengths of a plan, in order.
std::vector<double> leg_lengths_m(const MissionPlan& plan);

}  // namespace hp
