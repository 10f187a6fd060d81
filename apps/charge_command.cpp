#include "charge_command.h"

#include <cmath>

#include "hangarplan/geometry/errors.h"
#include "table.h"

namespace hp {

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

int run_charge_command(const ChargeCommandOptions& options, std::ostream& out) {
  if (options.legs_km.empty()) throw InputError("--legs-km", "", "expected at least one leg length");
  for (double d : options.legs_km)
    if (!(d > 0.0) || !std::isfinite(d)) throw InputError("--legs-km", "", "leg lengths must be positive numbers");
  const auto preset = parse_charging_preset(options.preset);
  if (!preset) throw InputError("--preset", options.preset, "expected paper or physical");
  if (!(options.range_km > 0.0)) throw InputError("--range-km", "", "expected a positive range");
  if (!(options.reserve_soc >= 0.0 && options.reserve_soc < 1.0)) throw InputError("--reserve-soc", "", "expected a value in [0, 1)");
  std::vector<double> legs_m;
  for (double d : options.legs_km) legs_m.push_back(d * 1000.0);
  const EnergyModel energy{options.range_km * 1000.0, 10.0, options.reserve_soc, 1.0};
  const StrategyComparison c = compare_strategies(legs_m, energy, *preset, SocPolicy::dynamic());
  out << comparison_markdown(c);
  for (const Schedule& s : c.schedules)
    if (!s.feasible()) {
      out << s.strategy << ": " << s.failure << "\n";
      return 1;
    }
  return 0;
}

}  // namespace hp
