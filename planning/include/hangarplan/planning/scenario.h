#pragma once
// The plain description of a planning run, as scenario.json gives it (docs/FORMATS.md) and data/
// reads it: the world (a grid or a mesh), the drone, charging, hangars, missions and the planner.
// Every name in the file is parsed once into the types here; nothing downstream parses again.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "hangarplan/charging/soc_policy.h"
#include "hangarplan/charging/strategy.h"
#include "hangarplan/geometry/cell_mask.h"
#include "hangarplan/geometry/georef.h"
#include "hangarplan/geometry/mesh_classes.h"
#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/vec.h"
#include "hangarplan/planning/altitude_assignment.h"
#include "hangarplan/planning/fleet_check.h"
#include "hangarplan/planning/planner_registry.h"

namespace hp {

// A mission endpoint or hangar position as written: a cell (grid worlds), a point, or a hangar id.
struct Endpoint {
  std::optional<Cell> cell;  // 0-based here; the file says 1-based [row, col]
  std::optional<Vec2> xy_m;
  std::optional<Vec2> lonlat;  // WGS 84 degrees (x longitude, y latitude): the world's origin or CRS places it
  std::optional<std::string> hangar;
  std::string path;          // key path, for error messages
};

// The paper's grid: R x C square cells with a building height each, listed or generated.
struct GridSpec {
  int rows = 1;
  int cols = 1;
  double cell_m = 1.0;
  std::map<int, int> building_counts;  // generator: height -> count
  std::vector<int> heights_m;          // explicit heights, row-major, row 1 first; empty = generate
};

// Where a mesh world's triangles come from and how they map into the planning frame: a source
// vertex v lands at to_z_up(v) * scale - offset_m. Shared by scenario.json and plan.json.
struct MeshSource {
  std::vector<std::string> files;  // absolute (resolved against the scenario's folder)
  double scale = 1.0;
  UpAxis up = UpAxis::z;
  Vec3 offset_m;
  std::optional<std::string> lod;  // CityJSON: the level of detail to take; none: each object's highest
  std::optional<std::string> crs;  // the map projection of the sources (world.crs); none: what they declare
};

// No layer above this, over the ground under it (the paper's and the regulators' ceiling).
constexpr double kCeilingM = 120.0;

// What a mesh world's layers_m are measured from: the ground under each point (flight_surface.h) or
// the planning frame's z = 0.
enum class LayersReference { ground, datum };

// A real city's geometry (mesh mode).
struct MeshSpec {
  MeshSource source;
  double resolution_m = 1.0;  // voxels
  double lattice_m = 5.0;     // the planners' lattice
  bool fill_interior = true;  // "solid" (true) or "surface"
  ClassSelection classes;     // world.obstacles, world.ground (mesh_classes.h)
  LayersReference layers_reference = LayersReference::ground;
  double ground_step_m = 10.0;  // the flight surface's grid over the ground (flight_surface.h)
  double tile_m = 0.0;          // world.tile_m, the voxel tiles' side (tile_grid.h); 0: the program's choice
};

using WorldSpec = std::variant<GridSpec, MeshSpec>;

// WGS84 position of the planning frame's (0, 0, 0): world.origin, grid or mesh.

struct DroneSpec {
  double speed_mps = 10.0;
  double endurance_s = 2400.0;
  double charge_range_factor = 0.85;
  double radius_m = 0.0;
  double safety_margin_m = 0.5;  // mesh mode: the clearance kept is radius_m + safety_margin_m
  double clearance_m() const { return radius_m + safety_margin_m; }
  double range_m() const { return speed_mps * endurance_s; }
  double charge_range_m() const { return charge_range_factor * range_m(); }
};

struct ChargingSpec {
  ChargingPreset preset = ChargingPreset::paper;
  StrategyChoice strategy{"DMCC", ProfileKind::mcc, TargetPolicy::dynamic};
  double reserve_soc = 0.0;
  SocPolicy dynamic = SocPolicy::dynamic();
  double min_stop_s = 0.0;  // the least time on a stop's pad, landing to take-off (charging meanwhile)
};

struct HangarEntry {
  std::string id;
  Endpoint where;               // cell, xy_m or lonlat
  std::optional<double> z_m;    // pad height; mesh mode without it: the top surface there (roof or ground)
  int pads = 1;
};

struct HangarSpec {
  double spacing_m = 12000.0;        // generator, when list is empty
  int pads = 1;                      // pads of generated hangars and of endpoints that become hangars
  std::vector<HangarEntry> list;
  bool generated() const { return list.empty(); }
};

struct MissionSpec {
  std::string id;
  Endpoint start;
  Endpoint goal;
  double release_s = 0.0;
  std::optional<int> layer_m;
  std::string path;
};

// The order the fleet planner inserts missions in (fleet.order).
enum class FleetOrder {
  priority,  // the paper's P descending, ties by release, then id
  release,   // release time, ties by id: first come, first served
};

// The rules a fleet shares its pads and airspace by.
// The scenario's fleet rules; their defaults are FleetRules' (fleet_check.h), defined once there.
struct FleetSpec {
  FleetRules rules;                     // separation, turnaround, time buffer (their defaults: fleet_check.h)
  std::optional<double> goal_dwell_s;   // how long a drone holds its goal's pad; none: to the end
  FleetOrder order = FleetOrder::priority;
};

struct PlannerSpec {
  PlannerKind kind = PlannerKind::irrt;
  PlannerParams params;
  std::size_t leg_iterations = 200000;
  double leg_time_s = 30.0;
  int max_replans = 20;
};

struct Scenario {
  std::string file;  // where it was read from, for messages
  std::uint64_t seed = 0;
  std::string epoch_utc = "2026-01-01T00:00:00Z";  // RFC 3339: the time every *_s counts from
  WorldSpec world;
  std::optional<GeoOrigin> origin;
  std::vector<int> layers_m{30, 60, 90, 120};
  DroneSpec drone;
  ChargingSpec charging;
  HangarSpec hangars;
  FleetSpec fleet;
  std::vector<MissionSpec> missions;
  PlannerSpec planner;
  PriorityWeights priority;

  const GridSpec* grid() const { return std::get_if<GridSpec>(&world); }
  const MeshSpec* mesh() const { return std::get_if<MeshSpec>(&world); }
};

}  // namespace hp
