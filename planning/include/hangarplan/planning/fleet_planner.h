#pragma once
// The fleet planner: prioritized planning in space and time (as in the multi-agent path-finding
// literature: reservation tables). Every mission's start pad is held at its release; then the missions
// are inserted one at a time in the fleet's order (FleetOrder: the paper's priority P, or release
// time), each at the earliest arrival that the missions before it leave room for: the search of
// fleet_search.h over (hangar, pad, free gap), at its own layer first, then the others, nearest first
// (a pinned mission at its own only). Missions that fit nowhere get a repair step: another pass with
// them first in the order, in which every other mission whose route of the pass before still fits
// keeps it, kept only if it plans more missions (a bounded number of passes, so the result never
// plans fewer missions than one pass). What fits nowhere is left unplanned with the
// reason, typed (FleetFailure) and for people (the pad and the missions holding it, or the leg with
// no path). The result passes check_fleet by construction.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "hangarplan/planning/fleet_ledger.h"
#include "hangarplan/planning/fleet_stats.h"
#include "hangarplan/planning/fleet_timeline.h"
#include "hangarplan/planning/pipeline.h"

namespace hp {

struct FleetPlanOptions {
  double max_delay_s = 8.0 * 3600.0;  // the latest a mission may arrive against its arrival planned alone
  std::size_t repair_passes = 2;      // passes with the missions that fit nowhere first (0: none)
  // The first-come-first-served ground-delay baseline (hangarbench --fleet): each mission, in the
  // same order, keeps its isolated route and layer and waits at its start until the whole route is
  // free; no waits at stops, no other hangars, no other layer.
  bool ground_delay = false;
  LegStoreOptions legs;  // where legs are kept between runs
  Diagnostics* progress = nullptr;  // told how far each pass is (stage "fleet pass": the missions inserted)
  // Threads for the missions searched ahead (0: one per core; a world that takes one query at a time,
  // World::concurrent_queries, gets one). The plan is the same bytes on any number.
  unsigned workers = 0;
  // Booking into a store: what it holds already, and the ledger each mission kept is committed to
  // (one pass, no repair: what is committed stays; a mission that fits nowhere is refused).
  std::vector<BookedMission> booked;
  FleetLedger* ledger = nullptr;
};

// Why a mission fits at no layer (the kind at its own layer, or the first layer's that names a cause).
// refused: the ledger refused it (its id was booked meanwhile).
enum class FleetFailure { none, no_route, start_pads_held, goal_pads_held, too_late, effort, refused };

struct FleetPlan {
  MissionsPlan plan;        // routes and schedules, the waits in the schedules' times
  FleetTimeline timeline;   // waypoint times, waits, pad bookings
  std::vector<double> delay_s;  // per mission: arrival at the goal against the mission planned alone (0 if unplanned)
  std::vector<FleetFailure> failure;  // per mission: none if planned
  FleetStats stats;
};

// The fleet's rules and order as the scenario gives them.
struct FleetConfig {
  FleetRules rules;
  std::optional<double> goal_dwell_s;
  FleetOrder order = FleetOrder::priority;
  std::vector<int> layers_m;
};
FleetConfig fleet_config(const Scenario& scenario);

FleetPlan plan_fleet(const Scenario& scenario, const World& world, const std::vector<MissionEnds>& ends, const FleetPlanOptions& options = {});

// A fleet planner that stays up between calls (a booker taking orders through the day): the
// network's legs and mission planner, the layers' search networks and everything reserved are kept,
// so that a call costs its own missions' searches, not the loading of what came before. Each call
// is one pass in the fleet's order (no repair: with a ledger, what is committed stays) against what
// is reserved, and what it plans stays reserved for the calls after it. The legs are written to the
// store when the session ends (and every LegLibraryConfig::save_every_s while legs are planned).
// Calls must give scenarios with the settings the session was made with. Not for concurrent calls
// (each call searches on every core itself).
class FleetSession {
 public:
  FleetSession(const Scenario& settings, const World& world, const LegStoreOptions& legs = {});
  ~FleetSession();
  FleetSession(const FleetSession&) = delete;
  FleetSession& operator=(const FleetSession&) = delete;

  // Booked outside the session (a store's missions and outages): reserved from now on.
  void add_booked(const BookedMission& booked);
  // Everything reserved forgotten (after a cancellation: one mission's room cannot be taken back alone).
  void clear_booked();
  // The scenario's missions planned as plan_fleet plans them with options (booked: added for good
  // first; repair_passes and legs are not read).
  FleetPlan plan(const Scenario& orders, const std::vector<MissionEnds>& ends, const FleetPlanOptions& options = {});

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hp
