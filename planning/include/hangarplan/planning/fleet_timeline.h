#pragma once
// A plan in time: when each drone is where, and which pad it holds. For missions planned as if alone
// (today's planner; the fleet planner is to come), the pads are assigned in order of arrival, each to
// the pad of its hangar that is free first, so that hangarplan check names every double booking the
// isolated plans make.

#include <optional>
#include <vector>

#include "hangarplan/planning/fleet_check.h"
#include "hangarplan/planning/pipeline.h"

namespace hp {

struct TimedMission {
  std::vector<std::vector<double>> leg_times_s;  // per leg, one per waypoint: depart + 3-D distance / speed
  std::vector<double> wait_s;                    // per stop: time on the pad beyond charging (0 when planned alone)
};

struct FleetTimeline {
  std::vector<std::optional<TimedMission>> missions;  // parallel to the plan's missions; none if unplanned
  std::vector<PadBooking> bookings;                    // in order of from_s
};

FleetTimeline isolated_timeline(const Scenario& scenario, const World& world, const MissionsPlan& plan);

// Times along a polyline flown at constant speed from depart_s.
std::vector<double> waypoint_times_s(const std::vector<Vec3>& waypoints_m, double depart_s, double speed_mps);

}  // namespace hp
