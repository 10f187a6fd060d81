#pragma once
// Generated grid scenarios for the fleet tests: n x n cells with the building counts, hangars spacing_m
// apart with one pad each, drones 5 min at their goal; missions between cells.

#include <cstddef>
#include <map>
#include <string>

#include "hangarplan/planning/scenario.h"

namespace hp::test {

inline Scenario grid_fleet(const std::string& file, int n, std::map<int, int> buildings, std::uint64_t seed, double spacing_m) {
  Scenario s;
  s.file = file;
  s.world = GridSpec{.rows = n, .cols = n, .cell_m = 2000.0, .building_counts = std::move(buildings), .heights_m = {}};
  s.seed = seed;
  s.hangars.spacing_m = spacing_m;
  s.hangars.pads = 1;
  s.fleet.goal_dwell_s = 300.0;
  return s;
}

// Mission k ("m<k>", at missions[k]) from cell start to cell goal.
inline void add_cell_mission(Scenario& s, Cell start, Cell goal, double release_s) {
  MissionSpec m;
  m.id = "m" + std::to_string(s.missions.size());
  m.path = "missions[" + std::to_string(s.missions.size()) + "]";
  m.start.cell = start;
  m.start.path = m.path + ".start";
  m.goal.cell = goal;
  m.goal.path = m.path + ".goal";
  m.release_s = release_s;
  s.missions.push_back(m);
}

}  // namespace hp::test
