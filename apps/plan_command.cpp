#include "plan_command.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <sstream>

#include "atomic_file.h"
#include "grid_plan.h"
#include "plan_json.h"
#include "table.h"

namespace hp {

int run_plan_command(const PlanCommandOptions& options, std::ostream& out, std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario scenario = load_scenario(options.scenario);
  const GridPlan plan = plan_grid_scenario(scenario, {options.seed});
  const double elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  const auto& hangars = plan.setup.hangars;
  Table table({"mission", "layer", "stops", "coarse km", "fine km", "longest leg km", "re-plans"});
  for (const MissionOutcome& o : plan.outcomes) {
    if (!o.plan) continue;
    const MissionPlan& m = *o.plan;
    double fine = 0.0, longest = 0.0;
    for (const PlannedLeg& leg : m.legs) {
      fine += leg.length_m;
      longest = std::max(longest, leg.length_m);
    }
    table.add_row({m.id, std::to_string(m.layer_m) + " m", std::to_string(m.hangar_sequence.size() - 2),
                   fixed(m.coarse_length_m / 1000.0, 2), fixed(fine / 1000.0, 2), fixed(longest / 1000.0, 2),
                   std::to_string(m.replans)});
  }
  out << table.markdown();
  for (const MissionOutcome& o : plan.outcomes) {
    if (!o.plan) continue;
    out << "mission " << o.plan->id << ":";
    for (int h : o.plan->hangar_sequence) out << " " << hangars[h].id;
    out << "\n";
  }
  out << plan.outcomes.size() << " missions, " << hangars.size() << " hangars, seed " << plan.seed << ", "
      << fixed(elapsed_ms, 1) << " ms\n";

  if (!plan.all_planned()) {
    for (const MissionOutcome& o : plan.outcomes)
      if (!o.plan) err << "infeasible: " << o.failure << "\n";
    if (!options.output.empty()) err << "nothing written to " << options.output << "\n";
    return 1;
  }
  if (!options.output.empty()) {
    write_file_atomically(options.output, plan_to_json(scenario, plan).dump(1) + "\n");
    out << "wrote " << options.output << "\n";
  }
  return 0;
}

}  // namespace hp
