#include "hangarplan/charging/strategy_comparison.h"

namespace hp {

double StrategyComparison::reduction(const std::string& against) const {
  double dmcc = 0.0, other = 0.0;
  for (std::size_t k = 0; k < strategies.size(); ++k) {
    if (strategies[k] == "DMCC") dmcc = schedules[k].charge_s;
    if (strategies[k] == against) other = schedules[k].charge_s;
  }
  return other > 0.0 ? 100.0 * (dmcc - other) / other : 0.0;
}

StrategyComparison compare_strategies(const std::vector<double>& legs_m, const EnergyModel& energy, ChargingPreset preset,
                                      const SocPolicy& dynamic) {
  StrategyComparison c{legs_m, paper_strategy_names(), {}};
  for (const std::string& name : c.strategies)
    c.schedules.push_back(schedule_mission(legs_m, 0.0, energy, make_strategy(*parse_strategy(name), preset, dynamic)));
  return c;
}

}  // namespace hp
