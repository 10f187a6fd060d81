#pragma once
// Table 6 of the paper for any leg sequence: the charge time at each intermediate hangar under each
// of the paper's four strategies, the dynamic target SOC, totals and DMCC's reductions.

#include <string>
#include <vector>

#include "hangarplan/charging/soc_policy.h"
#include "hangarplan/charging/timeline.h"

namespace hp {

struct StrategyComparison {
  std::vector<double> legs_m;
  std::vector<std::string> strategies;            // CC100, DCC, MCC100, DMCC
  std::vector<Schedule> schedules;                // one per strategy
  double reduction(const std::string& against) const;  // DMCC vs `against`, in % (negative = shorter)
};

StrategyComparison compare_strategies(const std::vector<double>& legs_m, const EnergyModel& energy,
                                      const std::string& preset, const SocPolicy& dynamic);

// Markdown: one row per leg (charge minutes at the hangar before it), totals, reductions.
std::string comparison_markdown(const StrategyComparison& c);

}  // namespace hp
