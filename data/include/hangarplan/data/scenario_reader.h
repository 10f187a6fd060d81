#pragma once
// scenario.json (format hangarplan.scenario/1, docs/FORMATS.md), read strictly into a Scenario:
// unknown keys, wrong types and values out of range are errors naming the file and key path.

#include <cstdint>
#include <optional>
#include <string>

#include "hangarplan/planning/scenario.h"

namespace hp {

// Throws InputError naming the file and key path of the first problem.
Scenario load_scenario(const std::string& file);
// The same from the text itself; file names it in errors and is the folder relative mesh paths
// are resolved against.
Scenario parse_scenario(const std::string& text, const std::string& file);

// What the command line may override; strategy and planner names are parsed as the scenario's are.
struct ScenarioOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<std::string> strategy;
  std::optional<std::string> planner;
};

// Throws InputError naming the option for an unknown name.
void apply_overrides(Scenario& scenario, const ScenarioOverrides& overrides);

}  // namespace hp
