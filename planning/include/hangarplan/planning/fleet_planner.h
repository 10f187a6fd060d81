#pragma once
// The fleet planner: prioritized planning in space and time (as in the multi-agent path-finding
// literature: reservation tables). Missions in the paper's priority order (P descending, ties by
// release time, then id) reserve pads and flights; each later mission is fitted around what is
// reserved: it waits on the pad before a take-off (a wait does not charge further: the drone waits
// at its target SOC), or waits at its start for the whole route, or, where it waited for a stop's
// pad, goes round that stop (the earliest arrival of these is kept); a stop whose pads keep it out
// (held to the end, or not free within max_delay_s) is dropped from its hangar graph and the sequence
// planned again (A* over the hangars still usable); if it cannot be fitted at its layer, it tries
// the other layers (nearest first); a mission that fits nowhere is left unplanned with the reason.
// A mission whose start pad was taken while it waited gets the pad to itself in another pass. No
// waiting in the air. The result passes check_fleet by construction.

#include <string>
#include <vector>

#include "hangarplan/planning/fleet_timeline.h"
#include "hangarplan/planning/pipeline.h"

namespace hp {

struct FleetPlanOptions {
  double max_delay_s = 8.0 * 3600.0;   // the longest wait a mission may collect over its take-offs
  std::size_t max_avoided_stops = 8;  // stops a mission re-routes around (full pads) before it tries another layer
  // The first-come-first-served ground-delay baseline (hangarbench --fleet): each mission, in the
  // same order, keeps its isolated route and layer and waits at its start until the whole route is
  // free; no waits at stops, no other hangars, no other layer.
  bool ground_delay = false;
};

struct FleetPlan {
  MissionsPlan plan;        // routes and schedules, the waits in the schedules' times
  FleetTimeline timeline;   // waypoint times, waits, pad bookings
  std::vector<double> delay_s;  // per mission: arrival at the goal against the mission planned alone (0 if unplanned)
};

FleetPlan plan_fleet(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, const FleetPlanOptions& options = {});

}  // namespace hp
