#pragma once
// plan.json (format hangarplan.plan/1, docs/FORMATS.md) as plain data: what the writer writes and
// the reader reads, one set of types, so that write(read(file)) gives the file back byte for byte.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/vec.h"
#include "hangarplan/planning/altitude_assignment.h"
#include "hangarplan/planning/scenario.h"

namespace hp {

inline constexpr const char* kPlanFormat = "hangarplan.plan/1";

struct GridWorldDoc {
  int rows = 0, cols = 0;
  double cell_m = 0.0;
  std::vector<int> heights_m;  // row-major, row 1 (south) first
  int height_m(int row, int col) const { return heights_m[static_cast<std::size_t>(row) * cols + col]; }
};

struct MeshWorldDoc {
  MeshSource source;
  double resolution_m = 1.0;
  double lattice_m = 5.0;
  bool fill_interior = true;
  double clearance_m = 0.0;
  Box3 bounds_m;
  std::size_t triangles = 0;
  std::vector<ImportedFile> import;
};

struct PlanDroneDoc {
  double speed_mps = 10.0, endurance_s = 0.0, range_m = 0.0, charge_range_m = 0.0, radius_m = 0.0, safety_margin_m = 0.0;
};

struct PlanHangarDoc {
  std::string id;
  Vec3 position_m;
};

struct PlanChargingDoc {
  std::string preset, strategy;
  double t_1c_s = 0.0, reserve_soc = 0.0;
};

struct PlanLegDoc {
  std::string from, to;
  double length_m = 0.0;
  std::string planner;
  std::string stopped_by;  // completed, iterations or clock
  bool collision_free = false;
  bool within_range = false;
  std::string checker;
  std::optional<double> min_clearance_m;
  std::vector<Vec3> waypoints_m;
};

struct PlanStopDoc {
  std::string hangar;
  double arrive_s = 0, soc_arrive = 0, soc_target = 0, charge_s = 0, depart_s = 0;
};

struct PlanScheduleDoc {
  std::string strategy;
  double release_s = 0;
  std::vector<PlanStopDoc> stops;
  double flight_s = 0, charge_s = 0, total_s = 0, arrive_s = 0, soc_at_goal = 0;
};

struct PlanMissionDoc {
  std::string id, start, goal;
  double release_s = 0.0;
  int layer_m = 0;
  bool layer_pinned = false;
  Priority priority;
  std::vector<std::string> hangar_sequence;
  double coarse_length_m = 0.0, length_m = 0.0;
  int replans = 0;
  std::vector<PlanLegDoc> legs;
  std::optional<PlanScheduleDoc> schedule;
  // Departure time of leg k: the release, or the charge stop before it.
  double leg_depart_s(std::size_t k) const;
};

struct PlanDoc {
  std::string file;  // where it was read from or is written to, for messages
  std::uint64_t seed = 0;
  std::variant<GridWorldDoc, MeshWorldDoc> world;
  std::optional<GeoOrigin> origin;
  std::vector<int> layers_m;
  PlanDroneDoc drone;
  std::vector<PlanHangarDoc> hangars;
  PlanChargingDoc charging;
  std::vector<PlanMissionDoc> missions;

  const GridWorldDoc* grid() const { return std::get_if<GridWorldDoc>(&world); }
  const MeshWorldDoc* mesh() const { return std::get_if<MeshWorldDoc>(&world); }
  const PlanHangarDoc* hangar(const std::string& id) const;
};

}  // namespace hp
