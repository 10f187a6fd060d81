#pragma once
// How late or early each mission of a fleet plan may run, all else as planned, before it loses a pad
// or a separation: its whole timeline (stays, pad bookings and flights) shifted by one delay. For
// each pair of flight segments of two missions, the delays at which they conflict form an interval
// (conflict_delays, exact to a microsecond); for each pair of bookings of one pad, an interval too
// (their holds, turnaround included, overlap). A mission's late slack is the nearest such interval
// above 0, its early slack the nearest below; 0 if it conflicts as planned. Pairs further apart in
// time than horizon_s are not looked at: a slack beyond the horizon is reported as infinity.

#include <limits>
#include <string>
#include <vector>

#include "hangarplan/planning/fleet_check.h"

namespace hp {

struct MissionSlack {
  std::string mission;
  double late_s = std::numeric_limits<double>::infinity();   // may run this much late (infinity: beyond the horizon)
  double early_s = std::numeric_limits<double>::infinity();  // ... this much early
  std::string late_against, early_against;                    // the mission it would meet first (empty: none)
};

inline constexpr double kSlackHorizon_s = 900.0;

// Per mission of `missions` (ids as in the input), in that order.
std::vector<MissionSlack> mission_slack(const FleetInput& input, const std::vector<std::string>& missions, double horizon_s = kSlackHorizon_s);

}  // namespace hp
