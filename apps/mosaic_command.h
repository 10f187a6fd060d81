#pragma once
// hangarplan mosaic: the city-scale scenario without outside data. The real NYC tiles of
// ../shared/data/cities (Midtown East, Turtle Bay) laid on a street grid (geometry/mosaic.h) over
// size x size metres, written as two binary STL files (buildings.stl; ground.stl, one flat quad) and
// a scenario with the docked drone and seeded missions between street points (each its own, or a
// dock network's).

#include <cstdint>
#include <ostream>
#include <string>

#include "terminal_diagnostics.h"

namespace hp {

struct MosaicOptions {
  double size_m = 10000.0;
  std::string dir = "mosaic";  // gets buildings.stl, ground.stl and mosaic.json
  std::string data;            // the city data folder; empty: $HANGARPLAN_CITY_DATA, else ../shared/data/cities
  std::uint64_t seed = 7;
  int missions = 20;
  double release_over_s = 0.0;  // the missions' releases spread evenly over this; 0: all at 0
  int docks = 0;                // a dock network of this many hangars the missions fly between; 0: each mission's ends are its own
  int pads = 2;                 // of every hangar
  double goal_dwell_s = 600.0;  // with docks: how long a drone holds its goal dock's pad
  double min_stop_s = 60.0;     // with docks: the least time a drone stands on a dock it stops at (charging.min_stop_s)
  std::string planner = "irrt";  // the scenario's leg planner (planner.name)
  std::string order = "priority";  // fleet.order: priority (the paper's P) or release
};

struct MosaicFiles {
  std::string scenario;
  std::size_t triangles = 0;
};

// Throws InputError naming --data (and the file) if the NYC tiles are not there.
MosaicFiles write_mosaic(const MosaicOptions& options, Diagnostics& diagnostics);
int run_mosaic_command(const MosaicOptions& options, TerminalDiagnostics& diagnostics, std::ostream& out);

}  // namespace hp
