#pragma once
// scenario.json (format hangarplan.scenario/1, the contract in DESIGN.md), read strictly.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hangarplan/geometry/cell_mask.h"
#include "hangarplan/geometry/vec.h"
#include "hangarplan/charging/soc_policy.h"
#include "hangarplan/planning/altitude_assignment.h"
#include "hangarplan/planning/planner_registry.h"

namespace hp {

// A mission endpoint or hangar position as written: a 1-based cell, a point, or a hangar id.
struct Endpoint {
  std::optional<Cell> cell;  // 0-based here; the file says 1-based [row, col]
  std::optional<Vec2> xy_m;
  std::optional<std::string> hangar;
  std::string path;          // key path, for error messages
};

struct GridSpec {
  int rows = 0;
  int cols = 0;
  double cell_m = 0.0;
  std::map<int, int> building_counts;  // generator: height -> count
  std::vector<int> heights_m;          // explicit heights, row-major, row 1 first; empty = generate
};

// A real city's geometry (mesh mode); paths are absolute (resolved against the scenario's folder).
struct MeshSpec {
  std::vector<std::string> sources;
  double scale = 1.0;
  std::string up = "z";  // "z" or "y"
  Vec3 offset_m;         // a source vertex v lands at to_z_up(v) * scale - offset_m
  double resolution_m = 1.0;  // voxels
  double lattice_m = 5.0;     // the planners' lattice
  bool fill_interior = true;
};

// WGS84 position of the planning frame's (0, 0, 0): world.origin, grid or mesh.
struct GeoOriginSpec {
  double lat = 0.0;
  double lon = 0.0;
  double alt_m = 0.0;  // above mean sea level
};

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
  std::string preset = "paper";   // "paper" or "physical" (see charging/strategy.h)
  std::string strategy = "DMCC";  // CC100, DCC, MCC100, DMCC or "<profile>+<policy>"
  double reserve_soc = 0.0;
  SocPolicy dynamic = SocPolicy::dynamic();
};

struct HangarEntry {
  std::string id;
  Endpoint where;               // cell or xy_m
  std::optional<double> z_m;    // pad height; mesh mode without it: the top surface there (roof or ground)
};

struct HangarSpec {
  double spacing_m = 12000.0;        // generator, when list is empty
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

struct PlannerSpec {
  std::string name = "irrt";  // see planning/planner_registry.h
  PlannerParams params;
  std::size_t leg_iterations = 200000;
  double leg_time_s = 30.0;
  int max_replans = 20;
};

struct Scenario {
  std::string file;
  std::uint64_t seed = 0;
  GridSpec world;               // grid mode
  std::optional<MeshSpec> mesh; // mesh mode
  std::optional<GeoOriginSpec> origin;
  bool is_mesh() const { return mesh.has_value(); }
  std::vector<int> layers_m{30, 60, 90, 120};
  DroneSpec drone;
  ChargingSpec charging;
  HangarSpec hangars;
  std::vector<MissionSpec> missions;
  PlannerSpec planner;
  PriorityWeights priority;
};

// Throws InputError naming the file and key path of the first problem.
Scenario load_scenario(const std::string& file);

}  // namespace hp
