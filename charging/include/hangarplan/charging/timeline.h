#pragma once
// The energy model and the timeline of one mission (DESIGN.md item 11): the drone leaves the start
// at start_soc, each leg drains length / range of SOC, at every intermediate hangar it charges from
// the arrival SOC to the target set by the next leg (and stands there at least min_stop_s), and it
// does not charge at the goal.

#include <optional>
#include <string>
#include <vector>

#include "hangarplan/charging/strategy.h"

namespace hp {

struct EnergyModel {
  double range_m = 24000.0;  // d_max: the leg length that drains a full battery
  double speed_mps = 10.0;
  double reserve_soc = 0.0;  // no leg may end below this SOC
  double start_soc = 1.0;

  // The longest leg that can be flown at all (from a full battery, keeping the reserve).
  double max_leg_m() const { return range_m * (1.0 - reserve_soc); }
};

struct ScheduleStop {
  std::size_t hangar_index = 0;  // position in the mission's hangar sequence (1 .. n-2)
  double arrive_s = 0.0;
  double soc_arrive = 0.0;
  double soc_target = 0.0;  // the SOC at departure
  double charge_s = 0.0;
  double depart_s = 0.0;  // arrive_s plus the charge, or min_stop_s if that is longer
};

struct Schedule {
  std::string strategy;
  std::vector<ScheduleStop> stops;
  double release_s = 0.0;
  double flight_s = 0.0;
  double charge_s = 0.0;
  double total_s = 0.0;  // release to arrival at the goal
  double arrive_goal_s = 0.0;
  double soc_at_goal = 0.0;
  std::optional<std::size_t> infeasible_leg;  // 0-based leg that cannot be flown on the charge available
  std::string failure;
  bool feasible() const { return !infeasible_leg.has_value(); }
};

// The target for a leg of length d: the policy's target, raised to what the leg needs (d / range +
// reserve) if the policy asks for less; at most 1.
double required_target_soc(const ChargingStrategy& strategy, const EnergyModel& energy, double next_leg_m);

// min_stop_s: the least time a drone stands on the pad of a stop, landing to take-off (charging
// meanwhile); 0: a stop lasts its charge, as in the paper.
Schedule schedule_mission(const std::vector<double>& leg_lengths_m, double release_s, const EnergyModel& energy,
                          const ChargingStrategy& strategy, double min_stop_s = 0.0);

}  // namespace hp
