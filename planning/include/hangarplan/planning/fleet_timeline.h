#pragma once
// The plan in time of missions planned each as if alone (--isolated): the pads are assigned in order
// of arrival, each to the pad of its hangar that is free first, so that hangarplan check names every
// double booking and every conflict in the air that isolated plans make.

#include <vector>

#include "hangarplan/planning/pipeline.h"

namespace hp {

FleetTimeline isolated_timeline(const Scenario& scenario, const World& world, const MissionsPlan& plan);

// One route in time for given waits before each take-off (waits[0] at the start, waits[k] at stop
// k, beyond the stop's own time in the schedule: its charge or the least stop): the times along every leg, and the stays on the pads (the start from the release, each stop
// from landing to take-off, the goal from landing for goal_dwell_s or to the end).
struct RouteTiming {
  std::vector<std::vector<double>> leg_times_s;
  std::vector<PadStay> stays;
};
RouteTiming time_route(const MissionPlan& route, const Schedule& schedule, const std::vector<double>& waits,
                       const std::vector<Hangar>& hangars, double speed_mps, const std::optional<double>& goal_dwell_s);

// A plan in time as check_fleet takes it, straight from the planner's results (hangarplan check
// builds the same from plan.json alone: data/plan_document.h's fleet_input).
FleetInput fleet_input(const Scenario& scenario, const std::vector<Hangar>& hangars, const MissionsPlan& plan, const FleetTimeline& timeline);

// Times along a polyline flown at constant speed from depart_s.
std::vector<double> waypoint_times_s(const std::vector<Vec3>& waypoints_m, double depart_s, double speed_mps);
// The last of those times, by the same sums.
double landing_time_s(const std::vector<Vec3>& waypoints_m, double depart_s, double speed_mps);

}  // namespace hp
