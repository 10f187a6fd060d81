#pragma once
// The whole run over a scenario, grid or mesh, in the pipeline order of DESIGN.md: the world and its
// hangars, A* per mission (coarse), priority and layer, fine planning at that layer with re-plans
// (every leg checked by the world itself: the exact cell rule, or FCL and the triangles), the range
// re-check, then the charging schedule.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hangarplan/charging/timeline.h"
#include "hangarplan/planning/altitude_assignment.h"
#include "hangarplan/planning/mission_planner.h"
#include "mesh_world.h"
#include "plan_world.h"
#include "scenario.h"

namespace hp {

struct PlanOptions {
  std::optional<std::uint64_t> seed;     // overrides the scenario's
  std::optional<std::string> strategy;   // overrides the scenario's charging strategy
  std::optional<std::string> planner;    // overrides the scenario's local planner
  MeshWorldOptions mesh;
};

struct MissionResult {
  std::optional<std::vector<int>> coarse_sequence;  // A* on straight-line costs
  std::optional<Priority> priority;                 // for missions with a coarse sequence
  bool layer_pinned = false;
  MissionOutcome outcome;                           // the fine plan, or why there is none
  std::optional<Schedule> schedule;
};

struct ScenarioPlan {
  std::unique_ptr<PlanWorld> world;
  std::vector<MissionResult> missions;  // parallel to Scenario::missions
  std::uint64_t seed = 0;
  ChargingStrategy strategy;
  EnergyModel energy;
  bool all_planned() const;
};

// The world a scenario describes (grid or mesh).
std::unique_ptr<PlanWorld> make_world(const Scenario& scenario, const MeshWorldOptions& mesh);

ScenarioPlan plan_scenario(const Scenario& scenario, const PlanOptions& options);
// The pipeline over a world that is already built (the validation plans twice over one mesh).
ScenarioPlan plan_in_world(const Scenario& scenario, std::unique_ptr<PlanWorld> world, const PlanOptions& options);

// The leg lengths of a plan, in order.
std::vector<double> leg_lengths_m(const MissionPlan& plan);

}  // namespace hp
