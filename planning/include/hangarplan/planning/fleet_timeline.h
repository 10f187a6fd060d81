#pragma once
// The plan in time of missions planned each as if alone (--isolated): the pads are assigned in order
// of arrival, each to the pad of its hangar that is free first, so that hangarplan check names every
// double booking and every conflict in the air that isolated plans make.

#include <vector>

#include "hangarplan/planning/pipeline.h"

namespace hp {

FleetTimeline isolated_timeline(const Scenario& scenario, const World& world, const MissionsPlan& plan);

// Times along a polyline flown at constant speed from depart_s.
std::vector<double> waypoint_times_s(const std::vector<Vec3>& waypoints_m, double depart_s, double speed_mps);

}  // namespace hp
