#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

namespace hp {

struct PlanCommandOptions {
  std::string scenario;
  std::string output;  // empty: print the summary only
  std::optional<std::uint64_t> seed;
};

// Returns the exit code: 0 every mission planned, 1 some mission infeasible (nothing is written).
int run_plan_command(const PlanCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace hp
