#pragma once
// What the fleet planner did to plan a scenario: counts for people and benchmarks, not decisions.

#include <cstddef>

namespace hp {

struct FleetStats {
  std::size_t passes = 0;
  std::size_t legs_planned = 0;     // legs the planner planned, isolated plan included
  std::size_t legs_from_store = 0;  // legs read from the leg store (planned by an earlier run)
  std::size_t legs_reused = 0;      // requests for a leg answered from one planned (or read) before
  std::size_t expansions = 0;       // search entries taken out, over all passes
  std::size_t searches = 0;         // earliest-route searches (a mission at one layer), over all passes
  std::size_t searches_unproven = 0;  // of them, those that took a route not proven the earliest (FleetSearchConfig::exact_expansions)
  std::size_t routes_kept = 0;      // routes a repair pass took over from the pass before, unsearched
};

}  // namespace hp
