#pragma once
// plan.json read back (format hangarplan.plan/1) for the exports: strict, with key paths in errors,
// and refusing any leg that the planner did not verify collision-free.

#include <optional>
#include <string>
#include <vector>

#include "hangarplan/geometry/vec.h"

namespace hp {

struct PlanLegDoc {
  std::string from, to;
  double length_m = 0.0;
  std::vector<Vec3> waypoints_m;
};

struct PlanStopDoc {
  std::string hangar;
  double arrive_s = 0, soc_arrive = 0, soc_target = 0, charge_s = 0, depart_s = 0;
};

struct PlanScheduleDoc {
  std::string strategy;
  double release_s = 0, flight_s = 0, charge_s = 0, total_s = 0, soc_at_goal = 0;
  std::vector<PlanStopDoc> stops;
};

struct PlanMissionDoc {
  std::string id, start, goal;
  int layer_m = 0;
  std::vector<PlanLegDoc> legs;
  std::optional<PlanScheduleDoc> schedule;
  // Departure time of leg k (release, or the charge stop before it) and the times along its waypoints.
  double leg_depart_s(std::size_t k) const;
};

struct PlanHangarDoc {
  std::string id;
  Vec3 position_m;
};

struct GeoOrigin {
  double lat = 31.2304;  // the default for plans without one: People's Square, Shanghai
  double lon = 121.4737;
  double alt_m = 0.0;    // height of the planning frame's z = 0 above mean sea level
  bool given = false;
};

struct PlanDoc {
  std::string file;
  std::string world_kind;            // grid or mesh
  int rows = 0, cols = 0;            // grid
  double cell_m = 0.0;
  std::vector<int> heights_m;        // row-major, row 1 (south) first
  std::vector<std::string> sources;  // mesh
  double scale = 1.0;
  std::string up = "z";
  Vec3 offset_m;
  GeoOrigin origin;
  std::vector<int> layers_m;
  double speed_mps = 10.0;
  double range_m = 0.0;
  std::vector<PlanHangarDoc> hangars;
  std::vector<PlanMissionDoc> missions;

  const PlanHangarDoc* hangar(const std::string& id) const;
};

// Throws InputError (file, key path) on a malformed plan or an unverified leg.
PlanDoc read_plan(const std::string& file);

}  // namespace hp
