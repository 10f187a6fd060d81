#pragma once
// Table 6 of the paper for any leg sequence: the schedule of each of the paper's four strategies
// over the same legs, and DMCC's reductions against the others.

#include <string>
#include <vector>

#include "hangarplan/charging/strategy.h"
#include "hangarplan/charging/timeline.h"

namespace hp {

struct StrategyComparison {
  std::vector<double> legs_m;
  std::vector<std::string> strategies;            // CC100, DCC, MCC100, DMCC
  std::vector<Schedule> schedules;                // one per strategy
  double reduction(const std::string& against) const;  // DMCC vs `against`, in % (negative = shorter)
};

StrategyComparison compare_strategies(const std::vector<double>& legs_m, const EnergyModel& energy, ChargingPreset preset,
                                      const SocPolicy& dynamic);

}  // namespace hp
