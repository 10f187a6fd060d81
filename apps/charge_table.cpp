#include "charge_table.h"

#include "hangarplan/charging/strategy.h"
#include "table.h"

namespace hp {

double StrategyComparison::reduction(const std::string& against) const {
  double dmcc = 0.0, other = 0.0;
  for (std::size_t k = 0; k < strategies.size(); ++k) {
    if (strategies[k] == "DMCC") dmcc = schedules[k].charge_s;
    if (strategies[k] == against) other = schedules[k].charge_s;
  }
  return other > 0.0 ? 100.0 * (dmcc - other) / other : 0.0;
}

StrategyComparison compare_strategies(const std::vector<double>& legs_m, const EnergyModel& energy,
                                      const std::string& preset, const SocPolicy& dynamic) {
  StrategyComparison c{legs_m, paper_strategy_names(), {}};
  for (const std::string& name : c.strategies)
    c.schedules.push_back(schedule_mission(legs_m, 0.0, energy, *make_strategy(name, preset, dynamic)));
  return c;
}

std::string comparison_markdown(const StrategyComparison& c) {
  std::vector<std::string> header{"leg", "distance km"};
  for (const auto& s : c.strategies) header.push_back(s + " min");
  header.push_back("target SOC % (DMCC)");
  Table table(header);
  const Schedule* dmcc = nullptr;
  for (std::size_t k = 0; k < c.strategies.size(); ++k)
    if (c.strategies[k] == "DMCC") dmcc = &c.schedules[k];
  for (std::size_t leg = 0; leg < c.legs_m.size(); ++leg) {
    std::vector<std::string> row{std::to_string(leg + 1), fixed(c.legs_m[leg] / 1000.0, 2)};
    for (const Schedule& s : c.schedules) {
      if (leg == 0) row.push_back("");
      else if (leg - 1 < s.stops.size()) row.push_back(fixed(s.stops[leg - 1].charge_s / 60.0, 1));
      else row.push_back("infeasible");
    }
    row.push_back(leg == 0 || !dmcc || leg - 1 >= dmcc->stops.size() ? "" : fixed(100.0 * dmcc->stops[leg - 1].soc_target, 0));
    table.add_row(row);
  }
  std::vector<std::string> total{"total", ""};
  for (const Schedule& s : c.schedules) total.push_back(s.feasible() ? fixed(s.charge_s / 60.0, 1) : "infeasible");
  total.push_back("");
  table.add_row(total);
  std::string out = table.markdown();
  out += "DMCC charging time vs CC100 " + fixed(c.reduction("CC100"), 1) + " %, vs DCC " + fixed(c.reduction("DCC"), 1) +
         " %, vs MCC100 " + fixed(c.reduction("MCC100"), 1) + " %\n";
  return out;
}

}  // namespace hp
