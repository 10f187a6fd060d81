#include "hangarplan/charging/timeline.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace hp {
namespace {

// The value with that many decimals, however long (charging does not link the geometry library's
// text_format.h).
std::string decimals(double value, int places) {
  const int n = std::snprintf(nullptr, 0, "%.*f", places, value);
  std::string out(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::snprintf(out.data(), out.size() + 1, "%.*f", places, value);
  return out;
}

}  // namespace

double required_target_soc(const ChargingStrategy& strategy, const EnergyModel& energy, double next_leg_m) {
  const double fraction = next_leg_m / energy.range_m;
  return std::min(1.0, std::max(strategy.policy.target(fraction), fraction + energy.reserve_soc));
}

Schedule schedule_mission(const std::vector<double>& leg_lengths_m, double release_s, const EnergyModel& energy,
                          const ChargingStrategy& strategy, double min_stop_s) {
  Schedule out;
  out.strategy = strategy.name;
  out.release_s = release_s;
  double t = release_s;
  double soc = energy.start_soc;
  for (std::size_t k = 0; k < leg_lengths_m.size(); ++k) {
    const double d = leg_lengths_m[k];
    if (k > 0) {
      ScheduleStop stop;
      stop.hangar_index = k;
      stop.arrive_s = t;
      stop.soc_arrive = soc;
      stop.soc_target = std::max(soc, required_target_soc(strategy, energy, d));
      stop.charge_s = strategy.profile.charge_time_s(soc, stop.soc_target);
      stop.depart_s = t + std::max(stop.charge_s, min_stop_s);
      out.charge_s += stop.charge_s;
      t = stop.depart_s;
      soc = stop.soc_target;
      out.stops.push_back(stop);
    }
    const double drain = d / energy.range_m;
    if (soc - drain < energy.reserve_soc - 1e-12) {
      out.infeasible_leg = k;
      out.failure = "leg " + std::to_string(k + 1) + " (" + decimals(d, 0) + " m) needs " + decimals(100.0 * drain, 1) + " % SOC but at most " +
                    decimals(100.0 * (soc - energy.reserve_soc), 1) + " % is available above the " + decimals(100.0 * energy.reserve_soc, 1) +
                    " % reserve";
      return out;
    }
    const double flight = d / energy.speed_mps;
    out.flight_s += flight;
    t += flight;
    soc -= drain;
  }
  out.arrive_goal_s = t;
  out.total_s = t - release_s;
  out.soc_at_goal = soc;
  return out;
}

}  // namespace hp
