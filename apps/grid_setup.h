#pragma once
// Turns a grid scenario into the things the planner works on: the world (explicit or generated
// buildings), the hangars (listed or generated) and each mission's start and goal hangar.

#include <vector>

#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/planning/hangar_graph.h"
#include "scenario.h"

namespace hp {

struct MissionEnds {
  int start = 0;  // index into GridSetup::hangars
  int goal = 0;
};

struct GridSetup {
  GridWorld world;
  std::vector<Hangar> hangars;
  std::vector<MissionEnds> missions;  // parallel to Scenario::missions
};

// Throws InputError (file and key path) when an endpoint is off the map, in a building, an unknown
// hangar, equal to its mission's other end, or when the hangars cannot be connected.
GridSetup build_grid_setup(const Scenario& scenario);

}  // namespace hp
