#pragma once
// The CLI's commands, callable in-process (the tests do).

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "hangarplan/geometry/progress.h"

namespace hp {

struct PlanCommandOptions {
  std::string scenario;
  std::string output;  // empty: print the tables only
  std::optional<std::uint64_t> seed;
  std::optional<std::string> strategy;
  std::optional<std::string> planner;
  bool compare_strategies = false;
  std::optional<std::string> cache_dir;  // mesh worlds: the voxel cache (default: default_cache_dir())
  double max_memory_gib = 8.0;           // mesh worlds: refuse voxel grids estimated above this
  Progress* progress = nullptr;
};

// Returns the exit code: 0 every mission planned, 1 some mission infeasible (nothing is written).
int run_plan_command(const PlanCommandOptions& options, std::ostream& out, std::ostream& err);

struct ChargeCommandOptions {
  std::vector<double> legs_km;
  std::string preset = "paper";
  double range_km = 24.0;
  double reserve_soc = 0.0;
};

int run_charge_command(const ChargeCommandOptions& options, std::ostream& out);

}  // namespace hp
