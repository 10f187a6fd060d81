#pragma once
// What the planning pipeline needs from a world, grid or mesh: its hangars, each mission's ends, a
// LayerSpace per layer, the space whose obstacles count as buildings for the priority, the world's
// own check of a flown leg, and its description in plan.json.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hangarplan/planning/hangar_graph.h"
#include "hangarplan/planning/layer_space.h"
#include "hangarplan/planning/mission_planner.h"

namespace hp {

struct MissionEnds {
  int start = 0;  // hangar index
  int goal = 0;
};

class PlanWorld {
 public:
  virtual ~PlanWorld() = default;
  virtual const std::vector<Hangar>& hangars() const = 0;
  virtual const std::vector<MissionEnds>& mission_ends() const = 0;  // parallel to Scenario::missions
  virtual std::map<int, const LayerSpace*> layers() const = 0;
  virtual const LayerSpace& buildings() const = 0;
  virtual LegCheck check_leg(const std::vector<Vec3>& waypoints_m) const = 0;
  virtual nlohmann::ordered_json world_json() const = 0;
  // One line for the terminal: what the world is and how it was built.
  virtual std::string summary() const = 0;
};

}  // namespace hp
