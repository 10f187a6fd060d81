#pragma once
// What the fleet planner did to plan a scenario: counts for people and benchmarks, not decisions.

#include <cstddef>

namespace hp {

struct FleetStats {
  std::size_t passes = 0;
  std::size_t legs_planned = 0;     // legs the planner planned, isolated plan included
  std::size_t legs_from_store = 0;  // legs read from the leg store (planned by an earlier run)
  std::size_t legs_reused = 0;      // requests for a leg answered from one planned (or read) before
  std::size_t expansions = 0;    // search entries taken out, over all passes
};

}  // namespace hp
