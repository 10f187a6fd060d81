#pragma once
// hangarplan plan: every mission of a scenario, as tables on the terminal and plan.json.

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "hangarplan/data/scenario_reader.h"
#include "terminal_diagnostics.h"
#include "world_options.h"

namespace hp {

struct PlanCommandOptions {
  std::string scenario;
  std::string output;  // empty: print the tables only
  ScenarioOverrides overrides;
  bool compare_strategies = false;
  bool isolated = false;  // plan every mission as if alone (the paper's tables), not as a fleet
  bool strict = false;    // all or nothing: write no plan when a mission cannot be planned
  bool every_leg = false;  // plan every leg of the network first, on every core (LegStoreOptions::every_leg)
  WorldOptions world;  // the cache folder and the memory budget
};

// Returns the exit code: 0 every mission planned, 1 some mission not planned (the others are written,
// the rest listed under "unplanned"; with strict, nothing is written).
int run_plan_command(const PlanCommandOptions& options, TerminalDiagnostics& diagnostics, std::ostream& out, std::ostream& err);

}  // namespace hp
