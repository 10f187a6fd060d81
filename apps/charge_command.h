#pragma once
// hangarplan charge: Table 6 of the paper for any leg sequence, the charge time at each intermediate
// hangar under each of the paper's four strategies, the dynamic target SOC, totals and DMCC's
// reductions.

#include <ostream>
#include <string>
#include <vector>

#include "hangarplan/charging/strategy_comparison.h"

namespace hp {

struct ChargeCommandOptions {
  std::vector<double> legs_km;
  std::string preset = "paper";
  double range_km = 24.0;
  double reserve_soc = 0.0;
};

int run_charge_command(const ChargeCommandOptions& options, std::ostream& out);

// Markdown: one row per leg (charge minutes at the hangar before it), totals, reductions.
std::string comparison_markdown(const StrategyComparison& c);

}  // namespace hp
