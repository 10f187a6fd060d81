#pragma once
// The independent check of a fleet plan, from its flights and pad bookings alone (hangarplan check
// runs it on plan.json): every pad booking on a pad that exists, no pad held by two drones at once
// (a pad is free again pad_turnaround_s after a drone leaves it), every stop inside its mission's
// booking, and no two drones in flight closer than separation_m horizontally while closer than
// vertical_separation_m vertically at the same instant. Drones move in straight lines at constant
// speed between consecutive timed waypoints; the closest approach of two such segments is solved
// exactly (a quadratic and a linear inequality in time), not sampled. With a time buffer b, every
// pair must stay clear with either one flown up to b early or late: two holds of a pad at least b
// apart, and no two flights that would conflict were one of them shifted by any delay in [-b, b].

#include <optional>
#include <string>
#include <vector>

#include "hangarplan/geometry/vec.h"

namespace hp {

struct FleetRules {
  double separation_m = 30.0;           // horizontal
  double vertical_separation_m = 15.0;  // at the same time as closer than separation_m horizontally
  double pad_turnaround_s = 60.0;       // a pad is free again this long after a drone leaves it
  double time_buffer_s = 0.0;           // any one mission may run this much early or late with no conflict
};

struct TimedWaypoint {
  Vec3 position_m;
  double time_s = 0.0;
};

// One mission's flights, each a polyline with a time per waypoint (non-decreasing).
struct FleetFlight {
  std::string mission;
  std::string from, to;  // hangar ids
  std::vector<TimedWaypoint> waypoints;
};

struct PadBooking {
  std::string hangar;
  int pad = 0;
  std::string mission;
  double from_s = 0.0;
  std::optional<double> to_s;  // none: to the end of the plan
};

// A time the mission stands on a hangar (take-off from the start, a stop, landing on the goal).
struct PadStay {
  std::string mission;
  std::string hangar;
  double from_s = 0.0;
  std::optional<double> to_s;
};

struct FleetInput {
  FleetRules rules;
  std::vector<std::pair<std::string, int>> hangar_pads;  // hangar id, number of pads
  std::vector<FleetFlight> flights;
  std::vector<PadBooking> bookings;
  std::vector<PadStay> stays;
};

struct FleetViolation {
  // time_buffer: a pair clear as planned that is not with one of them early or late by the buffer.
  enum class Kind { no_such_pad, pad_double_booked, stay_outside_booking, separation, time_buffer } kind;
  std::vector<std::string> missions;
  double time_s = 0.0;      // when it happens (the start of the overlap, the closest approach)
  double horizontal_m = 0.0;  // separation: the distances at that time
  double vertical_m = 0.0;
  std::string description;  // one line naming missions, hangars or legs, times and distances
};

std::vector<FleetViolation> check_fleet(const FleetInput& input);

// The kind as check --json and the viewer name it ("pad_double_booked", ...).
const char* violation_kind_name(FleetViolation::Kind kind);

// "12.3 min": how the fleet's messages give times.
std::string minutes_text(double seconds);

// The part of [t0, t1] (if any) in which two drones on straight constant-speed segments are closer
// than the rules allow, and the closest horizontal approach within it; exact.
struct SegmentMotion {
  Vec3 a, b;       // positions at t0 and t1
  double t0 = 0.0, t1 = 0.0;
};
struct Encounter {
  double from_s = 0.0, to_s = 0.0;  // the open interval of conflict
  double closest_s = 0.0;           // the time of the closest horizontal approach within it
  double horizontal_m = 0.0, vertical_m = 0.0;
};
std::optional<Encounter> segment_conflict(const SegmentMotion& p, const SegmentMotion& q, const FleetRules& rules);

// The open interval of delays d (negative: early) at which p, flown d later, conflicts with q, to a
// microsecond; nothing if no delay does. The set is an interval because it is convex: the pairs
// (time, delay) at which the two are too close are the preimage of a convex set under an affine
// map. The closest approach over time, a convex function of the delay, is minimised by golden
// section to find a point inside, and each end is bisected from there.
struct DelayInterval {
  double from_s = 0.0, to_s = 0.0;
};
std::optional<DelayInterval> conflict_delays(const SegmentMotion& p, const SegmentMotion& q, const FleetRules& rules);

// Whether p and q conflict were either flown by any delay within the rules' time buffer (without
// one: segment_conflict): the delay of p nearest 0 at which they do (inside the interval, so that
// the encounter breaks both limits) and the encounter then.
struct BufferedConflict {
  double delay_s = 0.0;
  Encounter encounter;
};
std::optional<BufferedConflict> conflict_within_buffer(const SegmentMotion& p, const SegmentMotion& q, const FleetRules& rules);

// The least delay (to a millisecond, upwards) after which p, flown that much later, no longer
// conflicts with q, by any delay within the rules' time buffer either. The delays at which the two
// conflict form an interval (above), so bisection finds its end.
double delay_past(const SegmentMotion& p, const SegmentMotion& q, const FleetRules& rules);

}  // namespace hp
