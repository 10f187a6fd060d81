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
#include "hangarplan/planning/fleet_check.h"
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
  ClassSelection classes;
  LayersReference layers_reference = LayersReference::ground;
  double ground_step_m = 10.0;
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
  int pads = 1;
};

struct PlanFleetDoc {
  FleetRules rules;  // time_buffer_s absent in plans written before it existed: 0
  int pads = 1;      // of generated hangars (each hangar says its own)
  std::optional<double> goal_dwell_s;  // none: a drone holds its goal's pad to the end
  std::string planner = "fleet";       // how the missions were planned: "fleet", or "isolated" (each as if alone)
  std::size_t violations = 0;          // what hangarplan check finds in this plan
  double total_delay_s = 0.0;          // of the planned missions, against each planned alone
};

struct PlanUnplannedDoc {
  std::string id;
  std::string reason;
};

struct PlanChargingDoc {
  std::string preset, strategy;
  double t_1c_s = 0.0, reserve_soc = 0.0;
  double min_stop_s = 0.0;  // absent in plans written before it existed: 0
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
  std::vector<double> times_s;  // one per waypoint, seconds from the plan's epoch, non-decreasing
};

struct PlanStopDoc {
  std::string hangar;
  double arrive_s = 0, soc_arrive = 0, soc_target = 0, charge_s = 0, wait_s = 0, depart_s = 0;
};

struct PlanScheduleDoc {
  std::string strategy;
  double release_s = 0;
  double start_wait_s = 0;  // on the start pad after the release, before take-off
  std::vector<PlanStopDoc> stops;
  double flight_s = 0, charge_s = 0, total_s = 0, arrive_s = 0, soc_at_goal = 0;
};

struct PlanAloneDoc {
  int layer_m = 0;
  std::vector<std::string> hangar_sequence;
};

struct PlanMissionDoc {
  std::string id, start, goal;
  double release_s = 0.0;
  int layer_m = 0;
  bool layer_pinned = false;
  int assigned_layer_m = 0;            // the layer its priority (or the scenario) gave it; read as layer_m where absent
  std::optional<PlanAloneDoc> alone;   // a fleet plan's mission: its route planned alone (what it was moved from)
  Priority priority;
  std::vector<std::string> hangar_sequence;
  double coarse_length_m = 0.0, length_m = 0.0;
  int replans = 0;
  double delay_s = 0.0;  // arrival at the goal against the mission planned alone
  std::vector<PlanLegDoc> legs;
  std::optional<PlanScheduleDoc> schedule;
};

struct PlanDoc {
  std::string file;  // where it was read from or is written to, for messages
  std::uint64_t seed = 0;
  std::string epoch_utc;  // RFC 3339: the time every *_s counts from
  std::variant<GridWorldDoc, MeshWorldDoc> world;
  std::optional<GeoOrigin> origin;
  std::vector<int> layers_m;
  PlanDroneDoc drone;
  PlanFleetDoc fleet;
  std::vector<PlanHangarDoc> hangars;
  PlanChargingDoc charging;
  std::vector<PlanMissionDoc> missions;
  std::vector<PlanUnplannedDoc> unplanned;
  std::vector<PadBooking> pad_bookings;

  const GridWorldDoc* grid() const { return std::get_if<GridWorldDoc>(&world); }
  const MeshWorldDoc* mesh() const { return std::get_if<MeshWorldDoc>(&world); }
  const PlanHangarDoc* hangar(const std::string& id) const;
};

// The plan as the fleet check sees it: the rules, the pads, the timed flights, the bookings and the
// times each drone stands on a hangar (from its release at the start, every stop, from landing at the
// goal for goal_dwell_s or to the end).
FleetInput fleet_input(const PlanDoc& plan);

}  // namespace hp
