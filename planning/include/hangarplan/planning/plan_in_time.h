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

// Calls f with each flight segment of a mission at its times, in flight order, until f returns true;
// whether one did. (Legs as planned, their waypoint times from the timed mission.)
template <class Legs, class F>
bool any_flight_segment(const Legs& legs, const TimedMission& timed, F f) {
  for (std::size_t leg = 0; leg < legs.size(); ++leg) {
    const auto& w = legs[leg].waypoints_m;
    const auto& t = timed.leg_times_s[leg];
    for (std::size_t i = 0; i + 1 < w.size(); ++i)
      if (f(SegmentMotion{w[i], w[i + 1], t[i], t[i + 1]})) return true;
  }
  return false;
}

struct FleetTimeline {
  std::vector<std::optional<TimedMission>> missions;  // parallel to the plan's missions; none if unplanned
  std::vector<PadBooking> bookings;                    // in order of from_s
};

}  // namespace hp
