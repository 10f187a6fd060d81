#pragma once
// The whole run over a scenario, in the pipeline order of docs/ARCHITECTURE.md: the world and its
// hangars (build_world), then plan_missions over any World: A* per mission (coarse), priority and
// layer, fine planning at that layer with re-plans (every leg checked by the world itself), the
// range re-check, then the charging schedule. Plain results; nothing is printed or written.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hangarplan/charging/strategy.h"
#include "hangarplan/charging/timeline.h"
#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/planning/altitude_assignment.h"
#include "hangarplan/planning/mission_planner.h"
#include "hangarplan/planning/scenario.h"
#include "hangarplan/planning/world.h"

namespace hp {

// How a world is built beyond what the scenario says (mesh worlds only).
struct WorldBuildOptions {
  std::string cache_dir;  // the voxel cache; empty: none
  std::uint64_t max_memory_bytes = std::uint64_t{8} << 30;  // the voxelizer's limit
};

struct BuiltWorld {
  std::unique_ptr<World> world;
  std::vector<MissionEnds> mission_ends;  // parallel to Scenario::missions
};

// The world a scenario describes (grid or mesh), with its hangars placed.
BuiltWorld build_world(const Scenario& scenario, const WorldBuildOptions& options, Diagnostics& diagnostics);

struct MissionResult {
  std::optional<std::vector<int>> coarse_sequence;  // A* on straight-line costs
  std::optional<Priority> priority;                 // for missions with a coarse sequence
  bool layer_pinned = false;
  MissionOutcome outcome;                           // the fine plan, or why there is none
  std::optional<Schedule> schedule;
};

struct MissionsPlan {
  std::vector<MissionResult> missions;  // parallel to Scenario::missions
  ChargingStrategy strategy;
  EnergyModel energy;
  bool all_planned() const;
};

// Plans the scenario's missions in `world` with its drone, charging, planner and priority settings
// (scenario.world is not read: any World will do).
MissionsPlan plan_missions(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends);

// A scenario's world and its plan.
struct ScenarioPlan {
  BuiltWorld built;
  MissionsPlan plan;
  const World& world() const { return *built.world; }
};

ScenarioPlan plan_scenario(const Scenario& scenario, const WorldBuildOptions& options, Diagnostics& diagnostics);

// The leg lengths of a plan, in order.
std::vector<double> leg_lengths_m(const MissionPlan& plan);

}  // namespace hp
