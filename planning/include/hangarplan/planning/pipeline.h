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
#include "hangarplan/planning/fleet_stats.h"
#include "hangarplan/planning/leg_library.h"
#include "hangarplan/planning/mesh_scene.h"
#include "hangarplan/planning/mission_planner.h"
#include "hangarplan/planning/plan_in_time.h"
#include "hangarplan/planning/scenario.h"
#include "hangarplan/planning/world.h"

namespace hp {

// How a world is built beyond what the scenario says (mesh worlds only).
struct WorldBuildOptions {
  std::string cache_dir;  // the voxel cache; empty: none
  std::uint64_t max_memory_bytes = kDefaultMemoryBytes;  // mesh worlds: the whole process's budget (memory_budget.h)
  std::uint64_t tile_memory_bytes = 0;  // mesh worlds: the tiles' own cap within it; 0: what the budget leaves them
  unsigned workers = 0;   // mesh worlds: tiles built at once; 0: one per core
};

class GridPlanWorld;
class MeshPlanWorld;

struct BuiltWorld {
  std::unique_ptr<World> world;
  std::vector<MissionEnds> mission_ends;  // parallel to Scenario::missions
  // The same world as the kind it was built as (exactly one is set), for what only that kind has
  // (a grid's cells; a mesh's import report, tiles and build figures): no caller casts a World.
  const GridPlanWorld* grid = nullptr;
  const MeshPlanWorld* mesh = nullptr;
};

// The world a scenario describes (grid or mesh), with its hangars placed.
BuiltWorld build_world(const Scenario& scenario, const WorldBuildOptions& options, Diagnostics& diagnostics);
// The settings build_world gives a mesh scenario's world (scenario.mesh() must be set).
MeshWorldConfig mesh_world_config(const Scenario& scenario, const WorldBuildOptions& options);

// A fleet mission's route as planned alone (its baseline): what it was moved from.
struct AloneRoute {
  int layer_m = 0;
  std::vector<int> hangar_sequence;
};

struct MissionResult {
  std::optional<std::vector<int>> coarse_sequence;  // A* on straight-line costs
  std::optional<Priority> priority;                 // for missions with a coarse sequence
  bool layer_pinned = false;
  int assigned_layer_m = 0;                         // the layer the priority (or the scenario) gave it
  MissionOutcome outcome;                           // the fine plan, or why there is none
  std::optional<Schedule> schedule;
  std::optional<AloneRoute> alone;                  // a fleet plan's mission: its route planned alone
};

struct MissionsPlan {
  std::vector<MissionResult> missions;  // parallel to Scenario::missions
  ChargingStrategy strategy;
  EnergyModel energy;
  bool all_planned() const;
};

// Where a planner keeps its legs between runs (the leg store, leg_store.h), and whom it tells when it
// cannot. An empty folder, or a world without a content key: no store.
struct LegStoreOptions {
  std::string cache_dir;
  Diagnostics* diagnostics = nullptr;
  // Plan every leg of the network first (every layer, every ordered pair of hangars within range),
  // on every core where the world allows it, and write them to the store: for a dense network whose
  // searches end up asking for most of its legs one at a time. The plan is the same either way.
  bool every_leg = false;
};

// What planning needs of a hangar network whatever its missions, from a scenario's drone, charging
// and planner settings: the charging strategy, the energy model, the hangar graph, the LegLibrary
// (legs planned once per (layer, from, to) and kept) and the MissionPlanner over them. Kept by a
// planner that stays up between calls (a booker), so that a new mission costs only its new legs.
class NetworkPlanner {
 public:
  NetworkPlanner(const Scenario& settings, const World& world, const LegStoreOptions& store = {});
  NetworkPlanner(const NetworkPlanner&) = delete;
  NetworkPlanner& operator=(const NetworkPlanner&) = delete;

  LegLibrary& legs() { return legs_; }
  // The legs planned into the store; a store that cannot be written is a warning.
  void save_legs();
  MissionPlanner& mission_planner() { return planner_; }
  const MissionPlanner& mission_planner() const { return planner_; }
  const ChargingStrategy& strategy() const { return strategy_; }
  const EnergyModel& energy() const { return energy_; }

 private:
  ChargingStrategy strategy_;
  EnergyModel energy_;
  HangarGraph graph_;
  LegLibrary legs_;
  MissionPlanner planner_;
  Diagnostics* diagnostics_;

  void plan_every_leg(const std::vector<int>& layers_m, const World& world);
};

// The missions of a scenario in a world, with its drone, charging, planner and priority settings
// (scenario.world is not read: any World will do), over a NetworkPlanner of its own or one shared
// (which must have the same settings), so routes at other layers and the fleet search's cost only
// their new legs.
class ScenarioPlanner {
 public:
  ScenarioPlanner(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, const LegStoreOptions& store = {});
  ScenarioPlanner(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, NetworkPlanner& shared);
  ScenarioPlanner(const ScenarioPlanner&) = delete;
  ScenarioPlanner& operator=(const ScenarioPlanner&) = delete;

  // Every mission as if it were alone: coarse A*, priorities, layers, fine routes, schedules. A
  // mission that cannot be flown at its assigned layer (and is not pinned to it) flies at the nearest
  // other layer that it can (lower on a tie).
  MissionsPlan plan_isolated();
  // Mission k at a given layer: its route, every leg
  // re-checked, and its schedule (or why not).
  MissionResult route(std::size_t k, int layer_m);

  LegLibrary& legs() { return network_.legs(); }
  void save_legs() { network_.save_legs(); }
  const MissionPlanner& mission_planner() const { return network_.mission_planner(); }
  const ChargingStrategy& strategy() const { return network_.strategy(); }
  const EnergyModel& energy() const { return network_.energy(); }

 private:
  const Scenario& scenario_;
  const World& world_;
  const std::vector<MissionEnds>& ends_;
  std::unique_ptr<NetworkPlanner> own_;
  NetworkPlanner& network_;
};

MissionsPlan plan_missions(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, const LegStoreOptions& store = {});

// How the missions share the world: each as if alone (the paper's tables), or as a fleet.
enum class FleetMode { fleet, isolated };

// A scenario's world and its plan in space and time.
struct ScenarioPlan {
  BuiltWorld built;
  MissionsPlan plan;
  FleetMode mode = FleetMode::fleet;
  FleetTimeline timeline;
  std::vector<double> delay_s;  // per mission: arrival at the goal against the mission planned alone
  FleetStats stats;             // the fleet planner's counts (all zero for isolated plans)
  const World& world() const { return *built.world; }
};

// every_leg: LegStoreOptions::every_leg.
ScenarioPlan plan_scenario(const Scenario& scenario, const WorldBuildOptions& options, Diagnostics& diagnostics,
                           FleetMode mode = FleetMode::fleet, bool every_leg = false);

// The layers a mission may fly at: its own first, then the others, nearest first (lower on a tie);
// a pinned mission its own only.
std::vector<int> layers_to_try(const std::vector<int>& layers_m, int own_layer_m, bool pinned);

// The leg lengths of a plan, in order.
std::vector<double> leg_lengths_m(const MissionPlan& plan);

}  // namespace hp
