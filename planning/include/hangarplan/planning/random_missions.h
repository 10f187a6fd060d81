#pragma once
// Missions drawn at random on a grid world, for fleet studies ("1 000 missions released over 8 h"):
// start and goal cells uniform over the grid, at least min_distance_m apart (centre to centre),
// release times uniform over the window, ids <prefix>0, <prefix>1, ... The draws come from the
// scenario's seed, so a scenario file stands for the same missions everywhere.

#include <cstdint>
#include <string>
#include <vector>

#include "hangarplan/planning/scenario.h"

namespace hp {

struct RandomMissionsSpec {
  int count = 1;
  double release_window_s = 0.0;  // releases uniform in [0, window]
  double min_distance_m = 0.0;    // between start and goal
  std::string id_prefix = "r";
};

// Throws SettingError (mission_distance) when the grid has no pair of cells that far apart.
std::vector<MissionSpec> random_missions(const GridSpec& grid, const RandomMissionsSpec& spec, std::uint64_t seed);

}  // namespace hp
