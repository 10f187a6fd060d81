#pragma once
// A plan in time, beside its routes: when each drone is where, how long it waits on a pad beyond
// charging, and which pad it holds when.

#include <optional>
#include <vector>

#include "hangarplan/planning/fleet_check.h"

namespace hp {

struct TimedMission {
  std::vector<std::vector<double>> leg_times_s;  // per leg, one per waypoint: depart + 3-D distance / speed
  double start_wait_s = 0.0;                     // on the start pad after the release, before take-off
  std::vector<double> wait_s;                    // per stop: time on the pad beyond charging
};

struct FleetTimeline {
  std::vector<std::optional<TimedMission>> missions;  // parallel to the plan's missions; none if unplanned
  std::vector<PadBooking> bookings;                    // in order of from_s
};

}  // namespace hp
